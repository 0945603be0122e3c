/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "emptyPolyPatch.H"
#include "wallPolyPatch.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OSspecific.H"

#include <fstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::openCsv()
{
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if
        (
            !pp.coupled() && !isA<emptyPolyPatch>(pp) && !isA<wallPolyPatch>(pp)
         && !polyPatch::constraintType(pp.type())
        )
        {
            fluxPatches_.append(pp.name());
        }
    }
    if (!Pstream::master()) return;
    const Time& runTime = mesh_.time();
    const fileName dir =
        runTime.rootPath()/runTime.globalCaseName()/"postProcessing"
       /"cfdDemFoam2D"/runTime.timeName();
    mkDir(dir);
    csv_.reset(new OFstream(dir/"coupling.csv"));
    csv_().precision(12);
    csv_()
        << "time,drag_x,drag_y,gradP_x,gradP_y,buoyancy_x,buoyancy_y,"
        << "hydro_x,hydro_y,fluidReaction_x,fluidReaction_y,"
        << "meanUp_x,meanUp_y,meanSlip_x,meanSlip_y";
    for (const word& p : fluxPatches_)
    {
        csv_() << ",flux_" << p.c_str();
    }
    csv_() << ",demSteps" << nl;
}


void Foam::demCoupling::writeCloud() const
{
    // Lagrangian cloud of this rank's particles (ParaView: paraFoam, or
    // foamToVTK -> VTK/lagrangian)
    const label n = label(xFluid_.size());
    // A fresh cloud at every write: numbered from 0, so that a write does
    // not depend on how many were made before (restart = uninterrupted)
    particle::particleCount_ = 0;
    IDLList<passiveParticle> list;
    DynamicList<label> ids;
    for (label i = 0; i < n; ++i)
    {
        if (centreCell_[i] >= 0)
        {
            list.append
            (
                new passiveParticle
                (
                    mesh_, mesh2D_.point3D(xFluid_[i]), centreCell_[i]
                )
            );
            ids.append(i);
        }
    }
    passiveParticleCloud cloud(mesh_, "particles", list);
    cloud.write();
    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), ids.size());
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), ids.size());
    IOField<vector> F(cloud.fieldIOobject("F", IOobject::NO_READ), ids.size());
    IOField<scalar> om(cloud.fieldIOobject("omega", IOobject::NO_READ), ids.size());
    IOField<label> id(cloud.fieldIOobject("origId", IOobject::NO_READ), ids.size());
    forAll(ids, k)
    {
        const label i = ids[k];
        d[k] = 2*sim_.particles.radius[i];
        U[k] = vector(sim_.particles.v[i].x(), sim_.particles.v[i].y(), 0);
        const dem::Vec2 Ft =
            i < label(Fdrag_.size())
          ? dem::Vec2(Fdrag_[i] + FgradP_[i] + Fbuoy_[i])
          : dem::Vec2(0, 0);
        F[k] = vector(Ft.x(), Ft.y(), 0);
        om[k] = sim_.particles.omega[i];
        id[k] = i;
    }
    d.write();
    U.write();
    F.write();
    om.write();
    id.write();
}


void Foam::demCoupling::writeParticleCsv() const
{
    // All particles as CSV in the case's time folder (restart input)
    const Time& runTime = mesh_.time();
    const label n = label(xFluid_.size());
    const fileName dir =
        runTime.rootPath()/runTime.globalCaseName()/runTime.timeName();
    mkDir(dir);
    const fileName tmpName = dir/"particles.csv.tmp";
    {
        std::ofstream os(tmpName);
        os.precision(17);
        os << "x,y,d,vx,vy,omega\n";
        for (label i = 0; i < n; ++i)
        {
            os << sim_.particles.x[i].x() << ',' << sim_.particles.x[i].y()
               << ',' << 2*sim_.particles.radius[i] << ','
               << sim_.particles.v[i].x() << ',' << sim_.particles.v[i].y()
               << ',' << sim_.particles.omega[i] << '\n';
        }
    }
    Foam::mv(tmpName, dir/"particles.csv");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demCoupling::patchFlux
(
    const surfaceScalarField& alphaPhi,
    const word& patchName
) const
{
    const label patchi = mesh_.boundaryMesh().findPatchID(patchName);
    scalar q = 0;
    if (patchi >= 0)
    {
        q = sum(alphaPhi.boundaryField()[patchi]);
    }
    return returnReduce(q, sumOp<scalar>());
}


bool Foam::demCoupling::writeSeries(const surfaceScalarField& alphaPhi)
{
    scalarList q(fluxPatches_.size());
    forAll(fluxPatches_, k)
    {
        q[k] = patchFlux(alphaPhi, fluxPatches_[k]);
    }
    const vector hydro = sumDrag_ + sumGradP_;
    if (csv_.valid())
    {
        OFstream& os = csv_();
        os  << mesh_.time().timeName() << ','
            << sumDrag_.x() << ',' << sumDrag_.y() << ','
            << sumGradP_.x() << ',' << sumGradP_.y() << ','
            << sumBuoy_.x() << ',' << sumBuoy_.y() << ','
            << hydro.x() << ',' << hydro.y() << ','
            << sumReaction_.x() << ',' << sumReaction_.y();
        // Mean particle velocity and slip u_f - u_p (current velocities,
        // fluid velocity at the particles when the forces were computed)
        dem::Vec2 up(0, 0), slip(0, 0);
        const label n = label(sim_.particles.size());
        for (label i = 0; i < n; ++i)
        {
            up += sim_.particles.v[i];
            if (i < label(Uf_.size())) slip += Uf_[i] - sim_.particles.v[i];
        }
        up /= max(n, 1);
        slip /= max(n, 1);
        os  << ',' << up.x() << ',' << up.y() << ',' << slip.x() << ','
            << slip.y();
        for (const scalar v : q)
        {
            os << ',' << v;
        }
        os << ',' << sim_.steps() << nl;
        os.flush();
    }

    // Steady criterion on the hydrodynamic force and the first open
    // patch's flux
    bool steady = false;
    const scalar F = mag(hydro);
    const scalar Q = q.size() ? mag(q[0]) : 0;
    if (lastForce_ >= 0)
    {
        const scalar dF = mag(F - lastForce_)/max(F, VSMALL);
        const scalar dQ = q.size() ? mag(Q - lastFlux_)/max(Q, VSMALL) : 0;
        change_ = max(dF, dQ);
        steady = steadyTol_ > 0 && change_ < steadyTol_;
    }
    lastForce_ = F;
    lastFlux_ = Q;
    return steady;
}


void Foam::demCoupling::write(const bool force) const
{
    const Time& runTime = mesh_.time();
    if (!runTime.writeTime() && !force)
    {
        return;
    }
    if (writeParticles_)
    {
        writeCloud();
        if (Pstream::master())
        {
            writeParticleCsv();
        }
    }
    if (runTime.writeTime())
    {
        // Every rank has written its fields and cloud before the state
        // that marks the time folder complete
        returnReduce(true, andOp<bool>());
        if (Pstream::master())
        {
            writeState();
        }
    }
}


// ************************************************************************* //
