/*---------------------------------------------------------------------------*\
    GenericUpdate.hpp -- the per-node IMB update (Eq. 14, 16, 17) with the
    reference operators (Bgk/Trt::relax): the generic path of the sweep
    (domain edges, cells shared by two disks) and the split collide().
    Internal to Simulation; the vectorised packets of
    streaming/FluidKernel.hpp run the same expressions.
\*---------------------------------------------------------------------------*/
#pragma once

#include "collision/equilibrium.hpp"
#include "imb/SolidFraction.hpp"
#include "lattice/D2Q9.hpp"
#include "particles/Disk.hpp"

#include <vector>

namespace lbm
{
namespace detail
{

//- Collide one node (Eq. 14); writes post-collision populations to out and
//  the per-entry forces on the disks
template<class C>
inline void collideNode
(
    const C& coll,
    const double f[9],
    double gx, double gy,
    int solid,
    const SolidMap& sm,
    const std::vector<double>& cellB,
    const std::vector<double>& entryB,
    const std::vector<Disk>& disks,
    bool forceOnSolid,
    double* entryFx, double* entryFy,
    double out[9],
    double& rho, double& ux, double& uy
)
{
    double jx, jy;
    moments(f, rho, jx, jy);
    const double B = solid < 0 ? 0.0 : cellB[solid];
    const double wF = forceOnSolid ? 1.0 : 1.0 - B;
    const double Fx = wF * gx;
    const double Fy = wF * gy;
    ux = (jx + 0.5 * Fx) / rho;
    uy = (jy + 0.5 * Fy) / rho;
    double delta[9];
    coll.relax(f, rho, ux, uy, Fx, Fy, 1.0 - B, delta);
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        out[i] = f[i] + delta[i];
    }
    // Rest population from mass conservation (see streaming/KernelNodes.hpp)
    auto closeMass = [&]()
    {
        out[0] = rho - (out[1] + out[2] + out[3] + out[4] + out[5] + out[6]
            + out[7] + out[8]);
    };
    if (solid < 0)
    {
        closeMass();
        return;
    }
    const SolidCell& sc = sm.cells[solid];
    double feqU[9];
    equilibria(rho, ux, uy, feqU);
    for (int e = sc.first; e < sc.first + sc.count; ++e)
    {
        const SolidEntry& en = sm.entries[e];
        const Disk& d = disks[en.body];
        // Solid velocity at the node: v + omega x r (2D)
        const double usx = d.vx - d.omega * en.ry;
        const double usy = d.vy + d.omega * en.rx;
        const double Bb = entryB[e];
        double feqS[9];
        equilibria(rho, usx, usy, feqS);
        double mx = 0.0;
        double my = 0.0;
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            // Omega^S of Eq. 16 (= solidCollision(), with shared equilibria)
            const int o = D2Q9::opposite(i);
            const double os = Bb * (f[o] - f[i] + feqS[i] - feqU[o]);
            out[i] += os;
            mx += os * D2Q9::cx(i);
            my += os * D2Q9::cy(i);
        }
        // Momentum gained by the fluid, taken from the disk (Eq. 17)
        entryFx[e] = -mx;
        entryFy[e] = -my;
    }
    closeMass();
}

} // namespace detail
} // namespace lbm
