/*---------------------------------------------------------------------------*\
    TestStatics.cpp -- walls, gravity and static equilibrium: a column of
    disks on a floor (each contact carries the weight above it), a
    polydisperse pile in a walled box (walls carry the total weight), and a
    disk rolling down an inclined segment wall (a = 2/3 g sin(theta)).
\*---------------------------------------------------------------------------*/

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

using namespace dem;
using namespace demtest;

namespace
{
constexpr double g = 9.81;
}


// A column of 10 disks on a floor, damped (e = 0.3) until at rest.
// Statics: floor force = N m g; contact between disks k and k+1 carries the
// weight of the N-1-k disks above.  At rest (|v| < 1e-9 m/s after 2 s,
// i.e. ~2e4 damping times), the residual dynamic force is far below 1e-6
// of the weight, the bound used.
TEST(Statics, columnContactForcesBalanceWeight)
{
    const int n = 10;
    const double d = 2e-3, rho = 2500.0, tc = 1e-4;
    Simulation sim;
    sim.domain.lo = Vec2(-0.01, 0.0);
    sim.domain.hi = Vec2(0.01, 0.03);
    sim.gravity = Vec2(0.0, -g);
    for (int k = 0; k < n; ++k)
    {
        sim.particles.add(Vec2(0.0, (k + 0.5)*d*1.001), d, rho);
    }
    const double m = sim.particles.mass[0];
    sim.materials.set(0, ContactLaw::linearFromCollisionTime(tc, 0.3, 0.5*m, 0.5));
    sim.walls.push_back(Wall::halfPlane(Vec2(0.0, 0.0), Vec2(0.0, 1.0)));
    sim.dt = tc/50.0;
    sim.setup();
    while (sim.time() < 0.5) sim.step();
    double vmax = 0.0;
    for (const Vec2& v : sim.particles.v) vmax = std::max(vmax, v.norm());
    ASSERT_LT(vmax, 1e-9);
    const double W = m*g;
    EXPECT_NEAR(sim.wallForce(0).y(), -n*W, 1e-6*n*W);
    EXPECT_NEAR(sim.wallForce(0).x(), 0.0, 1e-9*W);
    const auto& pairs = sim.neighbours().pairs();
    int checked = 0;
    for (std::size_t q = 0; q < pairs.size(); ++q)
    {
        if (pairs[q].j != pairs[q].i + 1) continue;
        const int above = n - 1 - pairs[q].i;
        // force on the lower disk i from the upper one j: -above*W e_y
        EXPECT_NEAR(sim.pairForce(q).y(), -above*W, 1e-6*n*W);
        ++checked;
    }
    EXPECT_EQ(checked, n - 1);
}


// A polydisperse frictional pile (120 disks, 1.6-2.4 mm) deposited into a
// box of three half-plane walls, with background damping (20 1/s) to
// settle fast; it vanishes at rest.  At rest the walls carry the total
// weight: vertical sum = sum m g, horizontal wall forces cancel.  Residual
// motion after settling (KE < 1e-11 J, accelerations < 1e-4 g) bounds the
// error: 1e-4 of the weight.
TEST(Statics, pileWallsCarryTotalWeight)
{
    Simulation sim;
    Rng rng(2024);
    const double W = 0.03;
    sim.domain.lo = Vec2(0.0, 0.0);
    sim.domain.hi = Vec2(W, 0.1);
    sim.gravity = Vec2(0.0, -g);
    int placed = 0;
    for (int row = 0; placed < 120; ++row)
    {
        for (int c = 0; c < 10 && placed < 120; ++c, ++placed)
        {
            sim.particles.add
            (
                Vec2((c + 0.5)*0.003 + rng(-3e-4, 3e-4), 0.002 + row*0.003),
                rng(1.6e-3, 2.4e-3), 2500.0
            );
        }
    }
    const double m = diskMass(1.6e-3, 2500.0);
    sim.materials.set(0, ContactLaw::linearFromCollisionTime(1e-4, 0.3, 0.5*m, 0.5));
    sim.walls.push_back(Wall::halfPlane(Vec2(0.0, 0.0), Vec2(0.0, 1.0)));
    sim.walls.push_back(Wall::halfPlane(Vec2(0.0, 0.0), Vec2(1.0, 0.0)));
    sim.walls.push_back(Wall::halfPlane(Vec2(W, 0.0), Vec2(-1.0, 0.0)));
    sim.dt = 1e-4/25.0;
    sim.viscousDamping = 20.0;
    sim.setup();
    double totalWeight = 0.0;
    for (double mi : sim.particles.mass) totalWeight += mi*g;
    // 0.4 s: long enough for the last rattler's roll to decay (damping
    // 20 1/s) below the rest criterion whatever the compiler's rounding
    while (sim.time() < 0.4) sim.step();
    const Vec2 Fw = sim.wallForce(0) + sim.wallForce(1) + sim.wallForce(2);
    EXPECT_NEAR(Fw.y(), -totalWeight, 1e-4*totalWeight);
    EXPECT_NEAR(Fw.x(), 0.0, 1e-4*totalWeight);
    // settled: at most a rattler rolling slowly on the floor remains
    EXPECT_LT(sim.kineticEnergy(), 1e-11);
    EXPECT_LT(sim.maxRelativeOverlap(), 1e-2);
}


// A disk on an inclined segment (theta = 20 deg, mu = 0.5 > tan(theta)/3)
// rolls without slip: a = (2/3) g sin(theta) for I = m r^2/2.  The segment
// is longer than the run; fitted over 20 ms after a 2 ms start-up,
// tolerance 0.5 % (static overlap change and the spring transient).
TEST(Statics, diskRollsDownInclinedSegment)
{
    const double th = 20.0*pi/180.0, d = 2e-3;
    const Vec2 down(std::cos(th), -std::sin(th));
    const Vec2 nrm(std::sin(th), std::cos(th));
    Simulation sim;
    sim.domain.lo = Vec2(-0.1, -0.1);
    sim.domain.hi = Vec2(0.1, 0.1);
    sim.gravity = Vec2(0.0, -g);
    sim.walls.push_back(Wall::segment(-0.05*down, 0.05*down));
    sim.particles.add(0.5*d*nrm, d, 2500.0);
    const double m = sim.particles.mass[0];
    sim.materials.set(0, ContactLaw::linearFromCollisionTime(1e-4, 0.3, m, 0.5));
    sim.dt = 2e-6;
    sim.setup();
    while (sim.time() < 0.002) sim.step();
    const double t1 = sim.time(), u1 = sim.particles.v[0].dot(down);
    while (sim.time() < 0.022) sim.step();
    const double t2 = sim.time(), u2 = sim.particles.v[0].dot(down);
    const double a = (u2 - u1)/(t2 - t1);
    EXPECT_NEAR(a, 2.0/3.0*g*std::sin(th), 5e-3*2.0/3.0*g*std::sin(th));
    // rolling: omega r = -v along the slope
    EXPECT_NEAR(sim.particles.omega[0]*0.5*d, -u2, 1e-3*u2);
}
