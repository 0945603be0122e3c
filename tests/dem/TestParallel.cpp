/*---------------------------------------------------------------------------*\
    TestParallel.cpp -- the OpenMP force loop has no races and a fixed
    reduction order: a dense, frictional, polydisperse system run with 1
    and with 2 threads gives bitwise identical positions, velocities and
    spins (pairs write their own slots, particles sum their pairs in the
    neighbour list's order).
\*---------------------------------------------------------------------------*/

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace dem;
using namespace demtest;

namespace
{

// ordered = false: random particle order, rolling resistance (generic
// kernel; most pairs cross the force blocks).  ordered = true: particles
// numbered by height, plain linear law (specialised kernel; most pairs lie
// inside a block).
ParticleSet runDense(int nThreads, bool ordered)
{
#ifdef _OPENMP
    omp_set_num_threads(nThreads);
#else
    (void)nThreads;
#endif
    Simulation sim;
    Rng rng(31);
    const double L = 0.1;
    sim.domain.lo = Vec2(0.0, 0.0);
    sim.domain.hi = Vec2(L, L);
    sim.domain.periodicX = true;
    sim.gravity = Vec2(0.0, -9.81);
    // 4000 disks (above the serial threshold of 2048 items per loop)
    struct Disk { Vec2 x; double d; Vec2 v; double w; };
    std::vector<Disk> disks;
    for (int i = 0; i < 4000; ++i)
    {
        const Vec2 x(rng(0.0, L), rng(0.001, 0.099));
        const double d = rng(1.2e-3, 2.0e-3);
        const Vec2 v(rng(-0.1, 0.1), rng(-0.1, 0.1));
        disks.push_back({x, d, v, rng(-10.0, 10.0)});
    }
    if (ordered)
    {
        std::sort(disks.begin(), disks.end(), [](const Disk& a, const Disk& b)
        {
            return a.x.y() < b.x.y();
        });
    }
    for (const Disk& k : disks)
    {
        sim.particles.add(k.x, k.d, 2500.0, 0, k.v, k.w);
    }
    const double m = diskMass(1.2e-3, 2500.0);
    ContactLaw law = ContactLaw::linearFromCollisionTime(1e-4, 0.5, 0.5*m, 0.4);
    law.rollingFriction = ordered ? 0.0 : 0.05;
    sim.materials.set(0, law);
    sim.walls.push_back(Wall::halfPlane(Vec2(0.0, 0.0), Vec2(0.0, 1.0)));
    sim.walls.push_back(Wall::halfPlane(Vec2(0.0, L), Vec2(0.0, -1.0)));
    sim.dt = 1e-4/50.0;
    sim.setup();
    for (int s = 0; s < 60; ++s) sim.step();
    EXPECT_GT(sim.contactCount(), 2048);
    return sim.particles;
}

} // namespace


TEST(Parallel, oneAndTwoThreadsBitwiseIdentical)
{
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#else
    // back to the caller's thread count however the test ends (skip,
    // failed ASSERT), so later tests in this binary run as configured
    struct RestoreThreads
    {
        const int saved = omp_get_max_threads();
        ~RestoreThreads() { omp_set_num_threads(saved); }
    } restoreThreads;
    // Two threads must really run (OMP_THREAD_LIMIT or OMP_DYNAMIC could
    // silently give one, and the comparison would prove nothing)
    omp_set_num_threads(2);
    int team = 0;
    #pragma omp parallel
    {
        #pragma omp single
        team = omp_get_num_threads();
    }
    if (team < 2)
    {
        GTEST_SKIP() << "only one OpenMP thread available (OMP_THREAD_LIMIT?)";
    }
    for (bool ordered : {false, true})
    {
        const ParticleSet a = runDense(1, ordered);
        const ParticleSet b = runDense(2, ordered);
        ASSERT_EQ(a.size(), b.size());
        long differ = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            differ += (a.x[i] != b.x[i]) || (a.v[i] != b.v[i])
                   || (a.omega[i] != b.omega[i]) || (a.f[i] != b.f[i]);
        }
        EXPECT_EQ(differ, 0) << "ordered = " << ordered;
    }
#endif
}
