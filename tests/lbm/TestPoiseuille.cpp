/*---------------------------------------------------------------------------*\
    TestPoiseuille.cpp -- plane Poiseuille flow between half-way bounce-back
    walls at y = 0 and y = H, validated against the analytic profile
        u(y) = G / (2 rho nu) y (H - y),   G = body force or -dp/dx,
    (e.g. Krueger et al., The Lattice Boltzmann Method, 2017, Sec. 5.3.1),
    with nodes at y = j + 1/2.

    - body force, BGK tau = 0.8: L2 error < 0.5 % at H = 20 (issue 3), and
      second-order convergence over H = 10, 20, 40 (diffusive scaling, tau
      fixed);
    - body force, TRT Lambda = 3/16: exact to round-off at four tau
      (Ginzburg et al. 2008: the wall sits exactly half-way for this
      Lambda and the parabola is a solution of the discrete scheme);
    - pressure inlet/outlet (Zou-He), TRT: same error bound and order.
    The L2 error is sqrt(sum (u - ua)^2 / sum ua^2).
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace lbm;

namespace
{

//- Step until the largest change of u over `every` steps is below tol
//  times the largest u; returns the number of steps taken
long runToSteady(Simulation& sim, int every, double tol, long maxSteps)
{
    std::vector<double> prev(sim.grid().size(), 0.0);
    for (long t = 0; t < maxSteps; t += every)
    {
        for (int k = 0; k < every - 1; ++k) { sim.step(); }
        sim.step(true);
        double dmax = 0.0, umax = 0.0;
        for (std::size_t n = 0; n < prev.size(); ++n)
        {
            dmax = std::max(dmax, std::abs(sim.ux()[n] - prev[n]));
            umax = std::max(umax, std::abs(sim.ux()[n]));
            prev[n] = sim.ux()[n];
        }
        if (dmax < tol * umax) { return t + every; }
    }
    return maxSteps;
}

//- L2 error of column x against G y (H - y) / (2 rho nu)
double l2Error(const Simulation& sim, int x, double G)
{
    const int H = sim.grid().ny;
    const double nu = (sim.tau() - 0.5) / 3.0;
    double num = 0.0, den = 0.0;
    for (int j = 0; j < H; ++j)
    {
        const double y = j + 0.5;
        const double ua = G / (2.0 * nu) * y * (H - y);
        const double u = sim.ux()[sim.grid().index(x, j)];
        num += (u - ua) * (u - ua);
        den += ua * ua;
    }
    return std::sqrt(num / den);
}

//- Steady-state tolerance on the change of u per 500 steps, relative.  The
//  slowest mode decays in H^2/(pi^2 nu) <= 2000 steps here, so the distance
//  to steady state is a few times the tolerance: 1e-14 for the round-off
//  test, 1e-10 (far below the O(1e-3) discretisation errors) otherwise.
double bodyForceError(int H, const std::string& coll, double tau,
                      double tol = 1e-10)
{
    LatticeSetup s;
    s.grid = Grid{4, H};
    s.bc.y = BoundaryY::wall;
    s.collision = coll;
    s.tau = tau;
    s.Lambda = 3.0 / 16.0;
    const double nu = (tau - 0.5) / 3.0;
    // u_max = 0.02 / (H/20): Mach ~ 0.03 at H = 20, diffusive scaling
    const double umax = 0.02 * 20.0 / H;
    s.gx = 8.0 * nu * umax / (H * H);
    Simulation sim(s);
    runToSteady(sim, 500, tol, 2000000);
    return l2Error(sim, 1, s.gx);
}

double pressureError(int H, double tau, const char* collision = "TRT")
{
    LatticeSetup s;
    s.grid = Grid{2 * H + 1, H};
    s.bc.x = BoundaryX::pressure;
    s.bc.y = BoundaryY::wall;
    s.collision = collision;
    s.tau = tau;
    // Exact walls (see pressureDrivenZouHeBgkSecondOrder)
    s.Lambda = 3.0 / 16.0;
    const double nu = (tau - 0.5) / 3.0;
    const double umax = 0.01 * 20.0 / H;
    const double G = 8.0 * nu * umax / (H * H);   // -dp/dx
    const double drho = G * (s.grid.nx - 1) / D2Q9::cs2;
    s.bc.rhoIn = 1.0 + 0.5 * drho;
    s.bc.rhoOut = 1.0 - 0.5 * drho;
    Simulation sim(s);
    runToSteady(sim, 500, 1e-10, 400000);
    // Middle column: rho = 1 there, so rho u = u to O(drho^2)
    return l2Error(sim, (s.grid.nx - 1) / 2, G);
}

} // namespace

TEST(Poiseuille, bodyForceBgkErrorBelowHalfPercent_H20)
{
    EXPECT_LT(bodyForceError(20, "BGK", 0.8), 5e-3);
}

TEST(Poiseuille, bodyForceBgkSecondOrder)
{
    const double e1 = bodyForceError(10, "BGK", 0.8);
    const double e2 = bodyForceError(20, "BGK", 0.8);
    const double e3 = bodyForceError(40, "BGK", 0.8);
    const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    RecordProperty("errors", std::to_string(e1) + " " + std::to_string(e2)
        + " " + std::to_string(e3));
    // Second order: each halving of h divides the error by ~4; 1.8 leaves
    // room for the O(h^3) remainder at H = 10
    EXPECT_GT(p1, 1.8) << e1 << " " << e2;
    EXPECT_GT(p2, 1.8) << e2 << " " << e3;
}

TEST(Poiseuille, bodyForceTrtMagicExactAtSeveralTau)
{
    // Round-off level: u ~ 1e-2 is built from O(1) populations, so ~1e-14
    // absolute = 1e-12 relative after the steady-state iteration; 1e-10
    // is far below any discretisation error (BGK: ~1e-3 here).
    for (double tau : {0.55, 0.8, 1.5, 3.0})
    {
        EXPECT_LT(bodyForceError(20, "TRT", tau, 1e-14), 1e-10)
            << "tau " << tau;
    }
}

TEST(Poiseuille, bodyForceBgkIsNotExactAtLargeTau)
{
    // Guards the previous test: BGK's wall slip grows with tau, so the same
    // setup must show an O(1e-2) error at tau = 3 (cannot pass by accident)
    EXPECT_GT(bodyForceError(20, "BGK", 3.0), 1e-3);
}

TEST(Poiseuille, pressureDrivenZouHeErrorAndOrder)
{
    const double e1 = pressureError(10, 0.8);
    const double e2 = pressureError(20, 0.8);
    const double e3 = pressureError(40, 0.8);
    EXPECT_LT(e2, 5e-3);
    EXPECT_GT(std::log2(e1 / e2), 1.8) << e1 << " " << e2;
    EXPECT_GT(std::log2(e2 / e3), 1.8) << e2 << " " << e3;
}

TEST(Poiseuille, pressureDrivenZouHeBgkSecondOrder)
{
    // TRT with Lambda = 3/16 makes the walls exact, so the test above
    // mostly sees the compressibility error (drho ~ H^-2 by construction).
    // BGK at tau = 0.8 adds the tau-dependent bounce-back wall error, so
    // this checks the walls and the Zou-He ends together converge at order 2
    // (The 0.5 % gate at H = 20 is the TRT test's; BGK measures 0.55 %
    // there, the wall error adding to the compressibility error.)
    const double e1 = pressureError(10, 0.8, "BGK");
    const double e2 = pressureError(20, 0.8, "BGK");
    const double e3 = pressureError(40, 0.8, "BGK");
    RecordProperty("errors", std::to_string(e1) + " " + std::to_string(e2)
        + " " + std::to_string(e3));
    EXPECT_GT(std::log2(e1 / e2), 1.8) << e1 << " " << e2;
    EXPECT_GT(std::log2(e2 / e3), 1.8) << e2 << " " << e3;
}
