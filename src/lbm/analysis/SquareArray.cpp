// Periodic square array of disks in creeping flow (SquareArray.hpp)
#include "analysis/SquareArray.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lbm
{

double sanganiAcrivosSquare(double c)
{
    // Sangani & Acrivos (1982), Table 1, square array: F / (mu U)
    const double table[][2] = {
        {0.05, 15.56}, {0.1, 24.83}, {0.2, 51.53}, {0.3, 102.90}};
    for (const auto& row : table)
    {
        if (std::abs(row[0] - c) < 1e-12) { return row[1]; }
    }
    throw std::invalid_argument
    (
        "no Sangani-Acrivos value for solid fraction " + std::to_string(c)
        + " (tabulated: 0.05, 0.1, 0.2, 0.3)"
    );
}

namespace
{

//- Mean fluid momentum per cell minus that of the solid cells moving with
//  the disks, i.e. the superficial velocity relative to the disks
double relativeFlux(const Simulation& sim, double W)
{
    double px, py;
    sim.totalMomentum(px, py);
    const double area = static_cast<double>(sim.grid().size());
    // Every cell moves at -W relative to the disks' frame except the
    // fluid: j_rel = j + W rho over the whole area (rho ~ 1)
    return px / area + W;
}

} // namespace

SquareArrayResult squareArrayDrag(const SquareArraySetup& s)
{
    if (!(s.c > 0.0 && s.c < M_PI / 4.0))
    {
        throw std::invalid_argument("solid fraction must be in (0, pi/4)");
    }
    if (s.perSide < 1 || s.L < 4)
    {
        throw std::invalid_argument("need perSide >= 1 and L >= 4 cells");
    }
    const int n = s.perSide;
    const double a = s.L * std::sqrt(s.c / M_PI);
    LatticeSetup ls = s.lattice;
    ls.grid = Grid{n * s.L, n * s.L};
    ls.bc.x = BoundaryX::periodic;
    ls.bc.y = BoundaryY::periodic;
    ls.forceWeighting = ForceWeighting::mixture;
    const double nu = (ls.tau - 0.5) / 3.0;
    // Body force of the target Re from the reference drag (any value near
    // it: F* does not depend on it in creeping flow)
    const double Fguess = 15.56 * std::pow(s.c / 0.05, 1.25);
    const double U0 = s.Re * nu / (2.0 * a);
    ls.gx = Fguess * nu * U0 / (double(s.L) * s.L);
    ls.gy = 0.0;
    // Fluid at rest on average when translating: disks at -W, W the
    // interstitial speed of the fixed array, U0 / (1 - c)
    const double W = s.translate ? U0 / (1.0 - s.c) : 0.0;
    std::vector<Disk> disks;
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            Disk d;
            // Off the lattice's symmetry lines: a generic position
            d.x = (i + 0.5) * s.L + 0.13;
            d.y = (j + 0.5) * s.L + 0.29;
            d.r = a;
            d.vx = -W;
            disks.push_back(d);
        }
    }
    ls.ux0 = s.translate ? -W * s.c : U0;
    Simulation sim(ls, disks);
    sim.initialise(1.0, ls.ux0, 0.0);

    // Check over a fraction of the viscous time L^2/nu; when translating,
    // over whole cell passages (the solid map repeats every cell)
    long every = std::max(200L, static_cast<long>(0.02 * s.L * s.L / nu));
    if (s.translate)
    {
        every = static_cast<long>(std::ceil(1.0 / W));
    }
    SquareArrayResult r;
    r.dCells = 2.0 * a;
    double prev = 0.0;
    for (long t = 0; t < s.maxSteps; t += every)
    {
        double fluxSum = 0.0, forceSum = 0.0;
        for (long k = 0; k < every; ++k)
        {
            if (s.translate)
            {
                for (Disk& d : disks)
                {
                    d.x -= W;
                    if (d.x < 0.0) { d.x += ls.grid.nx; }
                }
                sim.setDisks(disks, true);
            }
            sim.step();
            double fx, fy;
            sim.totalForce(fx, fy);
            forceSum += fx;
            // Cheap enough for the small test lattices: only translating
            // runs need the time average
            if (s.translate) { fluxSum += relativeFlux(sim, W); }
        }
        r.steps = t + every;
        const double F = forceSum / every / (n * n);
        r.U = s.translate ? fluxSum / every : relativeFlux(sim, 0.0);
        r.Fstar = F / (nu * r.U);
        if (std::abs(r.Fstar - prev) < s.tol * std::abs(r.Fstar))
        {
            r.converged = true;
            if (!s.translate)
            {
                // Column of nodes nearest the line midway between disks
                sim.step(true);
                const double xGap = disks[0].x - 0.5 * s.L;
                const int col = static_cast<int>(std::floor(
                    xGap - ls.grid.nx * std::floor(xGap / ls.grid.nx)));
                r.FstarGap = F / (nu * sim.columnFlux(col));
            }
            return r;
        }
        prev = r.Fstar;
    }
    return r;
}

} // namespace lbm
