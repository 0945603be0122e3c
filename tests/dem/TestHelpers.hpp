// Small helpers shared by the dem tests (deterministic random numbers,
// common set-ups).
#pragma once

#include "Simulation.hpp"

#include "../common/TempDir.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

namespace demtest
{

//- Deterministic uniform [0, 1) from a 64-bit Mersenne twister
struct Rng
{
    std::mt19937_64 g;
    explicit Rng(std::uint64_t seed) : g(seed) {}
    double operator()() { return (g() >> 11)*0x1.0p-53; }
    double operator()(double a, double b) { return a + (b - a)*(*this)(); }
};

//- Linear law from collision time tc and restitution e for two disks of
//  mass m (m* = m/2)
inline dem::ContactLaw linearLaw(double tc, double e, double m, double mu = 0)
{
    return dem::ContactLaw::linearFromCollisionTime(tc, e, 0.5*m, mu);
}

//- Mass of a disk of diameter d, density rho, unit depth
inline double diskMass(double d, double rho)
{
    return rho*dem::pi*0.25*d*d;
}

//- Step sim until the overlap (a callable, > 0 in contact) has risen above
//  zero and fallen back; returns the contact duration with both zero
//  crossings interpolated linearly between steps (< 0 if not finished
//  within maxSteps)
template<class Overlap>
double contactDuration(dem::Simulation& sim, Overlap overlap, int maxSteps)
{
    double prev = overlap(), tPrev = sim.time();
    double tStart = -1.0, tEnd = -1.0;
    for (int s = 0; s < maxSteps && tEnd < 0.0; ++s)
    {
        sim.step();
        const double now = overlap();
        if (prev <= 0.0 && now > 0.0)
        {
            tStart = tPrev + sim.dt*(-prev)/(now - prev);
        }
        if (tStart >= 0.0 && prev > 0.0 && now <= 0.0)
        {
            tEnd = tPrev + sim.dt*prev/(prev - now);
        }
        prev = now;
        tPrev = sim.time();
    }
    return tEnd >= 0.0 ? tEnd - tStart : -1.0;
}

using TempDir = testSupport::TempDir;

} // namespace demtest
