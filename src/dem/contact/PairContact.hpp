/*---------------------------------------------------------------------------*\
Class
    dem::PairContact

Description
    The particle-particle step of the force loop for one neighbour pair:
    minimum-image geometry, relative velocity at the contact point, the
    contact kernel (contactForce, or contactForceLinear for one plain linear
    law), and the force on i and torques on i and j it returns.  The pair's
    tangential history is updated in place and reset when the disks part;
    its elastic energy goes to energy[q].

    A value object of raw pointers built once per force evaluation, so the
    inlined call needs no reloads through the Simulation.  Scattering the
    result to the particles is the caller's job (Simulation::forces).

SourceFiles
    (header only: inlined into the force loop)
\*---------------------------------------------------------------------------*/
#pragma once

#include "contact/ContactLaw.hpp"
#include "neighbour/Domain.hpp"
#include "neighbour/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <type_traits>

namespace dem
{

struct PairContact
{
    PairEntry* pe;
    const Vec2* px;
    const Vec2* pv;
    const double* pw;
    const double* pr;
    const int* pmat;
    double* outE;
    //- nMat*nMat -> law index
    const int* lawOf;
    const ContactLaw* laws;
    int nMat;
    bool oneLaw;
    bool perX;
    bool perY;
    double Lx;
    double Ly;
    double depth;
    double h;
    //- one plain linear law: the specialised kernel applies
    bool plainLinear;
    LinearCoeffs lin;

    PairContact
    (
        NeighbourList& nlist,
        const ParticleSet& p,
        const Domain& domain,
        const MaterialTable& materials,
        const int* lawTable,
        int nMaterials,
        double dt,
        double* energy
    )
    :
        pe(nlist.pairs().data()),
        px(p.x.data()),
        pv(p.v.data()),
        pw(p.omega.data()),
        pr(p.radius.data()),
        pmat(p.material.data()),
        outE(energy),
        lawOf(lawTable),
        laws(materials.laws().data()),
        nMat(nMaterials),
        oneLaw(materials.laws().size() == 1),
        perX(domain.periodicX),
        perY(domain.periodicY),
        Lx(domain.length().x()),
        Ly(domain.length().y()),
        depth(p.depth),
        h(dt),
        plainLinear(oneLaw && isPlainLinear(laws[0])),
        lin(plainLinear ? linearCoeffs(laws[0]) : LinearCoeffs{})
    {}

    //- Pair q: force F on i, torques Ti, Tj; false if not in contact.
    //  Plain = std::true_type: the plain linear kernel (plainLinear set)
    template<class Plain>
    bool operator()(Plain, int q, Vec2& F, double& Ti, double& Tj) const
    {
        PairEntry& e = pe[q];
        const int i = e.i;
        const int j = e.j;
        // scalar components (no Eigen temporaries: avoids store-forwarding
        // stalls on the 16-byte reload)
        double dx = px[j].x() - px[i].x();
        double dy = px[j].y() - px[i].y();
        if (perX) dx = Domain::wrapComponent(dx, Lx);
        if (perY) dy = Domain::wrapComponent(dy, Ly);
        const double dist2 = dx*dx + dy*dy;
        const double rsum = pr[i] + pr[j];
        if (dist2 >= rsum*rsum || dist2 == 0.0)
        {
            e.history = ContactHistory{};
            outE[q] = 0.0;
            return false;
        }
        const double dist = std::sqrt(dist2);
        const double invDist = 1.0/dist;
        const double nx = dx*invDist, ny = dy*invDist;   // n, t = perp(n)
        const double delta = rsum - dist;
        const double li = pr[i] - 0.5*delta;
        const double lj = pr[j] - 0.5*delta;
        const double wl = pw[i]*li + pw[j]*lj;
        const double vx = pv[i].x() - pv[j].x() - wl*ny;
        const double vy = pv[i].y() - pv[j].y() + wl*nx;
        const ContactInput in
        {
            delta,
            vx*nx + vy*ny,
            -vx*ny + vy*nx,
            pw[i] - pw[j],
            e.meff,
            e.reff,
            depth,
            h,
            e.sqrtMeff,
            rsum
        };
        ContactOutput out;
        if constexpr (Plain::value)
        {
            out = contactForceLinear(lin, in, e.history);
        }
        else
        {
            const ContactLaw& law =
                oneLaw ? laws[0] : laws[lawOf[pmat[i]*nMat + pmat[j]]];
            out = contactForce(law, in, e.history);
        }
        F = Vec2(-out.normal*nx - out.tangential*ny,
                 -out.normal*ny + out.tangential*nx);
        Ti = li*out.tangential + out.rollingTorque;
        Tj = lj*out.tangential - out.rollingTorque;
        outE[q] = out.elasticEnergy;
        return true;
    }
};

} // namespace dem
