/*---------------------------------------------------------------------------*\
    TestImb.cpp -- Noble-Torczynski immersed moving boundary (seed Eq. 14-18).

    unit      B(eps) of Eq. 15 and Omega^S of Eq. 16 against hand values;
    property  a node with solid fraction 1 leaves collision with momentum
              rho (v + omega x r) exactly; the fluid momentum changes per
              step by exactly sum (1 - B) g minus the force on the disks
              (Newton's third law, a prescribed moving and rotating disk);
              a rotating disk at a symmetric position feels no net force
              and a torque opposing its rotation;
    validation  the seed's force balance (Eq. 19-20): a packing between a
              Zou-He pressure inlet and outlet, periodic in y, carries the
              total force H dP at steady state (the square arrays of
              Sangani & Acrivos: TestSquareArray.cpp).
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"
#include "imb/NobleTorczynski.hpp"
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace lbm;

namespace
{

//- Step until the total x force changes by less than tol (relative) over
//  `every` steps; returns that force
double runToSteadyForce(Simulation& sim, int every, double tol,
                        long maxSteps)
{
    double prev = 0.0;
    for (long t = 0; t < maxSteps; t += every)
    {
        for (int k = 0; k < every; ++k) { sim.step(); }
        double fx, fy;
        sim.totalForce(fx, fy);
        if (std::abs(fx - prev) < tol * std::abs(fx)) { return fx; }
        prev = fx;
    }
    ADD_FAILURE() << "no steady state in " << maxSteps << " steps";
    return prev;
}

Disk movingDisk()
{
    Disk d;
    d.x = 20.3;
    d.y = 19.6;
    d.r = 8.2;
    d.vx = 0.01;
    d.vy = -0.005;
    d.omega = 0.002;
    return d;
}

} // namespace

TEST(NobleTorczynski, weightBOfEq15)
{
    EXPECT_EQ(weightB(0.0, 0.8), 0.0);
    EXPECT_DOUBLE_EQ(weightB(1.0, 0.8), 1.0);
    // Hand value: eps = 1/2, tau = 1: 0.5 * 0.5 / (0.5 + 0.5) = 1/4
    EXPECT_DOUBLE_EQ(weightB(0.5, 1.0), 0.25);
    // B < eps for 0 < eps < 1 and B -> eps as tau grows
    EXPECT_LT(weightB(0.3, 0.6), 0.3);
    EXPECT_NEAR(weightB(0.3, 1e6), 0.3, 1e-6);
}

TEST(NobleTorczynski, solidCollisionOfEq16)
{
    // f = feq(rho, u): Omega^S vanishes when U_s = u, and its momentum is
    // rho (U_s - u) in general (sum c feq_i(Us) - sum c feq_-i(u) - ...)
    double f[9];
    equilibria(1.02, 0.03, -0.01, f);
    double mx = 0.0, my = 0.0;
    for (int i = 0; i < 9; ++i)
    {
        EXPECT_NEAR(solidCollision(i, f, 1.02, 0.03, -0.01, 0.03, -0.01),
                    0.0, 1e-17);
        const double o = solidCollision(i, f, 1.02, 0.03, -0.01, 0.0, 0.02);
        mx += o * D2Q9::cx(i);
        my += o * D2Q9::cy(i);
    }
    EXPECT_NEAR(mx, 1.02 * (0.0 - 0.03), 1e-16);
    EXPECT_NEAR(my, 1.02 * (0.02 + 0.01), 1e-16);
}

TEST(Imb, fullySolidNodeTakesSolidVelocity)
{
    LatticeSetup s;
    s.grid = Grid{40, 40};
    s.tau = 0.7;
    Simulation sim(s, {movingDisk()});
    lbmTest::perturbedState(sim);
    sim.stream();
    std::vector<double> rho(s.grid.size());
    for (std::size_t n = 0; n < rho.size(); ++n)
    {
        rho[n] = 0.0;
        for (int i = 0; i < 9; ++i) { rho[n] += sim.pdf()(i, n); }
    }
    sim.collide();
    const Disk d = movingDisk();
    int full = 0;
    for (int y = 0; y < s.grid.ny; ++y)
    {
        for (int x = 0; x < s.grid.nx; ++x)
        {
            const std::size_t n = s.grid.index(x, y);
            if (sim.solids().eps(n) < 1.0) { continue; }
            ++full;
            double jx = 0.0, jy = 0.0;
            for (int i = 0; i < 9; ++i)
            {
                jx += sim.pdf()(i, n) * D2Q9::cx(i);
                jy += sim.pdf()(i, n) * D2Q9::cy(i);
            }
            const double rx = x + 0.5 - d.x, ry = y + 0.5 - d.y;
            // O(0.01) momenta from nine O(0.1) terms: round-off ~1e-17
            EXPECT_NEAR(jx, rho[n] * (d.vx - d.omega * ry), 1e-15);
            EXPECT_NEAR(jy, rho[n] * (d.vy + d.omega * rx), 1e-15);
        }
    }
    // Cells fully inside: about pi (r - 1/sqrt 2)^2 = 176
    EXPECT_GT(full, 160);
}

namespace
{

void momentumBalance(ForceWeighting w)
{
    LatticeSetup s;
    s.grid = Grid{40, 40};
    s.tau = 0.7;
    s.collision = "TRT";
    s.gx = 2e-6;
    s.gy = -1e-6;
    s.forceWeighting = w;
    Simulation sim(s, {movingDisk()});
    lbmTest::perturbedState(sim);
    double sumW = 0.0;
    for (std::size_t n = 0; n < s.grid.size(); ++n)
    {
        sumW += w == ForceWeighting::fluid ? 1.0 - sim.B(n) : 1.0;
    }
    double px0, py0;
    sim.totalMomentum(px0, py0);
    double impulseX = 0.0, impulseY = 0.0, scale = 0.0;
    for (int t = 0; t < 100; ++t)
    {
        sim.step();
        double fx, fy;
        sim.totalForce(fx, fy);
        impulseX += s.gx * sumW - fx;
        impulseY += s.gy * sumW - fy;
        scale += std::abs(fx) + std::abs(fy);
    }
    double px, py;
    sim.totalMomentum(px, py);
    // Exact identity up to round-off of sums over 1600 cells (~1e-13 of
    // the impulse scale)
    EXPECT_NEAR((px - px0 - impulseX) / scale, 0.0, 1e-12);
    EXPECT_NEAR((py - py0 - impulseY) / scale, 0.0, 1e-12);
    EXPECT_GT(scale, 1e-3);  // the disk really exchanged momentum
}

} // namespace

TEST(Imb, fluidMomentumChangeEqualsMinusForceOnMovingDisk_fluidForce)
{
    momentumBalance(ForceWeighting::fluid);
}

TEST(Imb, fluidMomentumChangeEqualsMinusForceOnMovingDisk_mixtureForce)
{
    momentumBalance(ForceWeighting::mixture);
}

TEST(Imb, rotatingSymmetricDiskFeelsOnlyResistingTorque)
{
    LatticeSetup s;
    s.grid = Grid{40, 40};
    s.tau = 0.8;
    Disk d;
    d.x = 20.0;  // on a cell corner: the lattice is symmetric about it
    d.y = 20.0;
    d.r = 7.3;
    d.omega = 1e-3;
    Simulation sim(s, {d});
    for (int t = 0; t < 200; ++t) { sim.step(); }
    const Disk& r = sim.disks()[0];
    EXPECT_LT(r.torque, 0.0);
    // Four-fold symmetry: the net force cancels to round-off of the
    // per-cell contributions, O(|T|/r) each; with fused multiply-adds
    // (-march=native) mirrored cells round differently, so the bound is
    // 1e-9 |T|/r rather than a few ulp (a real asymmetry would be O(|T|/r))
    const double scale = std::abs(r.torque) / d.r;
    ::testing::Test::RecordProperty
    (
        "fx_over_scale", std::to_string(r.fx / scale)
    );
    EXPECT_NEAR(r.fx / scale, 0.0, 1e-9);
    EXPECT_NEAR(r.fy / scale, 0.0, 1e-9);
}

TEST(Imb, seedForceBalancePressureDrivenPacking)
{
    // Seed Eq. 19-20: total force on the packing = A dP = H cs2 (rho_in -
    // rho_out) at steady state.  Coarse packing: 8 disks of radius 3 in
    // 80 x 30, periodic in y (one crosses the y edge), Zou-He in x.
    // Measured: F / (A dP) = 0.99999 after 5000 steps.
    LatticeSetup s;
    s.grid = Grid{80, 30};
    s.bc.x = BoundaryX::pressure;
    s.bc.y = BoundaryY::periodic;
    s.collision = "TRT";
    s.tau = 0.8;
    const double drho = 2e-3;
    s.bc.rhoIn = 1.0 + 0.5 * drho;
    s.bc.rhoOut = 1.0 - 0.5 * drho;
    const double pos[8][2] = {{17.5, 5}, {25, 17.5}, {31, 28.5}, {37.5, 10},
                              {45, 22.5}, {50, 4}, {57.5, 15}, {62.5, 25}};
    std::vector<Disk> disks;
    for (const auto& p : pos)
    {
        Disk d;
        d.x = p[0] + 0.13;
        d.y = p[1] + 0.37;
        d.r = 3.0;
        disks.push_back(d);
    }
    Simulation sim(s, disks);
    const double F = runToSteadyForce(sim, 500, 1e-8, 200000);
    const double AdP = s.grid.ny * D2Q9::cs2 * drho;
    RecordProperty("F_over_AdP", std::to_string(F / AdP));
    // Issue 3 gate: 1 %.  The residual is the momentum-flux difference
    // rho u^2 between inlet and outlet and the viscous stress at the open
    // columns, O(Ma^2) and O(1/nx) here.
    EXPECT_NEAR(F / AdP, 1.0, 0.01);
}

TEST(Imb, rotatingDiskTorqueMatchesCouetteCellModel)
{
    // Steady Stokes flow around a disk of radius a spinning at omega in a
    // periodic L x L box.  Reference: Couette flow between concentric
    // cylinders (Batchelor 1967, An Introduction to Fluid Dynamics, Sec. 4.5),
    // torque per unit length T = -4 pi mu omega a^2 b^2/(b^2 - a^2), with the
    // box taken as a cell of equal area, pi b^2 = L^2, i.e.
    // T = -4 pi mu omega a^2/(1 - phi), phi = pi a^2/L^2.  Measured with this
    // setup (BGK, tau = 0.8, L = 12 a, 2 L^2/nu steps): T/T_cell = 0.986 at
    // a = 6.3, 0.992 at a = 8.3, 0.995 at a = 10.3 (the IMB boundary error
    // falls with resolution), so 2.5 % at a = 6.3; a wrong lever arm or
    // missing factor in Eq. 18 would be far outside.
    const double a = 6.3;
    const int L = 76;
    LatticeSetup s;
    s.grid = Grid{L, L};
    s.tau = 0.8;
    s.collision = "BGK";
    Disk d;
    d.x = L/2.0;
    d.y = L/2.0;
    d.r = a;
    d.omega = 1e-4;
    Simulation sim(s, {d});
    const double nu = (s.tau - 0.5)/3.0;   // lattice units, rho = 1
    const int steps = static_cast<int>(2.0*L*L/nu);
    for (int t = 0; t < steps; ++t) { sim.step(); }
    const double phi = M_PI*a*a/(double(L)*L);
    const double Tcell = -4.0*M_PI*nu*a*a*d.omega/(1.0 - phi);
    EXPECT_NEAR(sim.disks()[0].torque/Tcell, 1.0, 0.025);
}
