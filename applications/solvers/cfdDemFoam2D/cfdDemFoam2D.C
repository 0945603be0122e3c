/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM solver
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Application
    cfdDemFoam2D

Group
    grpLagrangianSolvers

Description
    Unresolved 2D CFD-DEM: the locally averaged incompressible Navier-Stokes
    equations (PIMPLE) on a mesh one cell thick, coupled to the disk DEM of
    src/dem (disks of the mesh depth), with the formulation (model A or B
    of Zhou et al. 2010), the drag law (libdragModels), the void fraction
    method, the interpolation and the momentum exchange selected in
    constant/couplingProperties (see src/cfdDemCoupling/demCoupling).

    Per fluid step: fluid forces on the particles from U, p at the current
    positions; DEM sub-cycled over the step (drag re-evaluated with the
    particle velocity at each sub-step); the mean drag spread to the cells;
    void fraction at the new positions; PIMPLE with the reaction of these
    forces.  Laminar (the cases are seepage and slow fluidisation).

    Reference:
    \verbatim
        Zhou, Z.Y., Kuang, S.B., Chu, K.W., Yu, A.B. (2010). Discrete
        particle simulation of particle-fluid flow: model formulations and
        their applicability. J. Fluid Mech. 661, 482-510.
    \endverbatim

Usage
    cfdDemFoam2D [-parallel]; the case format is in
    applications/solvers/cfdDemFoam2D/README.md.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "uniformDimensionedFields.H"
#include "demCoupling.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Unresolved 2D CFD-DEM solver: locally averaged incompressible flow"
        " (PIMPLE) coupled to the 2D disk DEM"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    // A start time left by an interrupted write is refused before any
    // field is read; a restart continues at the exact time of uniform/time
    demCoupling::checkStartTime(runTime);
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // The initial particles beside the initial fields (ParaView); a
    // restart's start time has them already
    if (!coupling.restarted())
    {
        coupling.write(true);
    }

    Info<< "\nStarting time loop\n" << endl;

    const scalar t0 = runTime.value();
    const scalar tEnd = runTime.endTime().value();
    clockTime clock;
    label step = 0;

    while (runTime.run())
    {
        runTime++;
        ++step;

        // Forces from the fluid state at the start of the step and the
        // current positions (weights of the current void fraction)
        coupling.computeForces(U, p);
        coupling.evolveDEM(runTime.deltaTValue());
        coupling.distributeForces();
        coupling.updateVoidFraction();
        alphaf = fvc::interpolate(alpha);

        #include "CourantNo.H"

        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        const bool steady = coupling.writeSeries(alphaPhi);
        // Fields first: the DEM state written last marks the time complete
        if (runTime.writeTime())
        {
            coupling.discardState();
        }
        runTime.write();
        coupling.write();

        // Progress: time, step, force, fluxes, steady measure, ETA
        const scalar elapsed = clock.elapsedTime();
        const scalar frac = (runTime.value() - t0)/max(tEnd - t0, SMALL);
        const vector Fh = coupling.totalDrag() + coupling.totalGradP();
        Info<< "Progress: step " << step << " t = " << runTime.timeName()
            << " (" << label(100*frac) << " %), hydrodynamic force ("
            << Fh.x() << ' ' << Fh.y() << ") N";
        for (const word& pn : coupling.fluxPatches())
        {
            Info<< ", flux " << pn << ' ' << coupling.patchFlux(alphaPhi, pn);
        }
        Info<< ", change/step " << coupling.changePerStep()
            << ", DEM steps " << coupling.dem().steps()
            << ", ETA " << (frac > 0 ? elapsed*(1 - frac)/frac : 0) << " s"
            << nl << endl;

        if (steady)
        {
            Info<< "Steady: relative change of the hydrodynamic force and"
                << " flux per step below steadyTolerance; stopping" << endl;
            coupling.discardState();
            runTime.writeAndEnd();
            coupling.write();
        }
    }

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
