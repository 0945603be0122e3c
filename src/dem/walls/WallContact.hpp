/*---------------------------------------------------------------------------*\
Class
    dem::WallContact

Description
    The particle-wall step of the force loop for one particle: its contacts
    with every wall, in wall order, added to the particle's force and
    torque.  Per (particle, wall) record: tangential history, the force on
    the wall, elastic energy and relative overlap; a record is reset when
    the contact ends.

    A value object of raw pointers built once per force evaluation (see
    contact/PairContact.hpp); Simulation::forces calls it for each
    particle after its pair contacts.

SourceFiles
    (header only: inlined into the force loop)
\*---------------------------------------------------------------------------*/
#pragma once

#include "contact/ContactLaw.hpp"
#include "particles/ParticleSet.hpp"
#include "walls/Wall.hpp"

#include <cstddef>
#include <vector>

namespace dem
{

struct WallContact
{
    const Wall* wl;
    int nw;
    //- per (particle k, wall w), index k*nw + w
    ContactHistory* wHist;
    Vec2* wForce;
    double* wEnergy;
    double* wOverlap;
    const Vec2* px;
    const Vec2* pv;
    const double* pw;
    const double* pr;
    const double* pm;
    const int* pmat;
    //- nMat*nMat -> law index
    const int* lawOf;
    const ContactLaw* laws;
    int nMat;
    double depth;
    double h;

    WallContact
    (
        const std::vector<Wall>& walls,
        std::vector<ContactHistory>& history,
        std::vector<Vec2>& force,
        std::vector<double>& energy,
        std::vector<double>& overlap,
        const ParticleSet& p,
        const MaterialTable& materials,
        const int* lawTable,
        int nMaterials,
        double dt
    )
    :
        wl(walls.data()),
        nw(static_cast<int>(walls.size())),
        wHist(history.data()),
        wForce(force.data()),
        wEnergy(energy.data()),
        wOverlap(overlap.data()),
        px(p.x.data()),
        pv(p.v.data()),
        pw(p.omega.data()),
        pr(p.radius.data()),
        pm(p.mass.data()),
        pmat(p.material.data()),
        lawOf(lawTable),
        laws(materials.laws().data()),
        nMat(nMaterials),
        depth(p.depth),
        h(dt)
    {}

    //- Add the wall contacts of particle k to its force F and torque T
    void operator()(int k, Vec2& F, double& T) const
    {
        for (int w = 0; w < nw; ++w)
        {
            const std::size_t s = static_cast<std::size_t>(k)*nw + w;
            const Wall& wall = wl[w];
            Vec2 nrm;
            const double dist = wall.distance(px[k], nrm);
            const double delta = pr[k] - dist;
            if (delta <= 0.0)
            {
                // the overlap is > 0 exactly while the record is in use
                if (wOverlap[s] != 0.0)
                {
                    wHist[s] = ContactHistory{};
                    wForce[s].setZero();
                    wEnergy[s] = 0.0;
                    wOverlap[s] = 0.0;
                }
                continue;
            }
            const Vec2 t = perp(nrm);
            const double l = pr[k] - delta;
            const Vec2 vrel = pv[k] + pw[k]*l*t - wall.velocity;
            const ContactInput in
            {
                delta,
                vrel.dot(nrm),
                vrel.dot(t),
                pw[k],
                pm[k],
                pr[k],
                depth,
                h,
                -1.0,
                pr[k]      // line contact of a disk on a flat
            };
            const ContactLaw& law =
                laws[lawOf[pmat[k]*nMat + wall.material]];
            const ContactOutput out = contactForce(law, in, wHist[s]);
            const Vec2 Fw = -out.normal*nrm + out.tangential*t;
            F += Fw;
            T += l*out.tangential + out.rollingTorque;
            wForce[s] = -Fw;
            wEnergy[s] = out.elasticEnergy;
            wOverlap[s] = delta/pr[k];
        }
    }
};

} // namespace dem
