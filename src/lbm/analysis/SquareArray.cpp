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

void checkSetup(const SquareArraySetup& s)
{
    if (!(s.c > 0.0 && s.c < M_PI / 4.0))
    {
        throw std::invalid_argument("solid fraction must be in (0, pi/4)");
    }
    if (s.perSide < 1 || s.L < 4)
    {
        throw std::invalid_argument("need perSide >= 1 and L >= 4 cells");
    }
}


//- The periodic lattice, its body force and the disks of one run
struct ArrayRun
{
    LatticeSetup ls;
    double a;       // disk radius [cells]
    double nu;      // lattice viscosity
    double W;       // disk speed when translating (0 otherwise)
    std::vector<Disk> disks;
};


ArrayRun arrayRun(const SquareArraySetup& s)
{
    const int n = s.perSide;
    ArrayRun run;
    run.a = s.L * std::sqrt(s.c / M_PI);
    LatticeSetup& ls = run.ls;
    ls = s.lattice;
    ls.grid = Grid{n * s.L, n * s.L};
    ls.bc.x = BoundaryX::periodic;
    ls.bc.y = BoundaryY::periodic;
    ls.forceWeighting = ForceWeighting::mixture;
    run.nu = (ls.tau - 0.5) / 3.0;
    // Body force of the target Re from the reference drag (any value near
    // it: F* does not depend on it in creeping flow)
    const double Fguess = 15.56 * std::pow(s.c / 0.05, 1.25);
    const double U0 = s.Re * run.nu / (2.0 * run.a);
    ls.gx = Fguess * run.nu * U0 / (double(s.L) * s.L);
    ls.gy = 0.0;
    // Fluid at rest on average when translating: disks at -W, W the
    // interstitial speed of the fixed array, U0 / (1 - c)
    run.W = s.translate ? U0 / (1.0 - s.c) : 0.0;
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            Disk d;
            // Off the lattice's symmetry lines: a generic position
            d.x = (i + 0.5) * s.L + 0.13;
            d.y = (j + 0.5) * s.L + 0.29;
            d.r = run.a;
            d.vx = -run.W;
            run.disks.push_back(d);
        }
    }
    ls.ux0 = s.translate ? -run.W * s.c : U0;
    return run;
}


//- Steps between convergence checks: a fraction of the viscous time
//  L^2/nu; when translating, whole cell passages (the solid map repeats
//  every cell)
long checkInterval(const SquareArraySetup& s, const ArrayRun& run)
{
    if (s.translate)
    {
        return static_cast<long>(std::ceil(1.0 / run.W));
    }
    return std::max(200L, static_cast<long>(0.02 * s.L * s.L / run.nu));
}


//- Sums over one check interval of the total x force and, when
//  translating, of the relative flux
struct IntervalSums
{
    double flux = 0.0;
    double force = 0.0;
};


IntervalSums runInterval
(
    const SquareArraySetup& s, ArrayRun& run, Simulation& sim, long every
)
{
    IntervalSums sum;
    for (long k = 0; k < every; ++k)
    {
        if (s.translate)
        {
            for (Disk& d : run.disks)
            {
                d.x -= run.W;
                if (d.x < 0.0) { d.x += run.ls.grid.nx; }
            }
            sim.setDisks(run.disks, true);
        }
        sim.step();
        double fx, fy;
        sim.totalForce(fx, fy);
        sum.force += fx;
        // Cheap enough for the small test lattices: only translating
        // runs need the time average
        if (s.translate) { sum.flux += relativeFlux(sim, run.W); }
    }
    return sum;
}


//- F* from Guo's velocity on the column of nodes nearest the line midway
//  between disks (one more step with the velocity kept)
double gapFstar
(
    const SquareArraySetup& s, const ArrayRun& run, Simulation& sim,
    double F
)
{
    sim.step(true);
    const int nx = run.ls.grid.nx;
    const double xGap = run.disks[0].x - 0.5 * s.L;
    const int col = static_cast<int>(std::floor(
        xGap - nx * std::floor(xGap / nx)));
    return F / (run.nu * sim.columnFlux(col));
}

} // namespace

SquareArrayResult squareArrayDrag(const SquareArraySetup& s)
{
    checkSetup(s);
    const int n = s.perSide;
    ArrayRun run = arrayRun(s);
    Simulation sim(run.ls, run.disks);
    sim.initialise(1.0, run.ls.ux0, 0.0);

    const long every = checkInterval(s, run);
    SquareArrayResult r;
    r.dCells = 2.0 * run.a;
    double prev = 0.0;
    for (long t = 0; t < s.maxSteps; t += every)
    {
        const IntervalSums sum = runInterval(s, run, sim, every);
        r.steps = t + every;
        const double F = sum.force / every / (n * n);
        r.U = s.translate ? sum.flux / every : relativeFlux(sim, 0.0);
        r.Fstar = F / (run.nu * r.U);
        if (std::abs(r.Fstar - prev) < s.tol * std::abs(r.Fstar))
        {
            r.converged = true;
            if (!s.translate) { r.FstarGap = gapFstar(s, run, sim, F); }
            return r;
        }
        prev = r.Fstar;
    }
    return r;
}

} // namespace lbm
