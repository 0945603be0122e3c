#include "Simulation.hpp"

#include <string>

namespace dem
{

SimulationState Simulation::state() const
{
    SimulationState s;
    s.time = time_;
    s.steps = steps_;
    s.dispBound = dispBound_;
    s.builds = nlist_.builds();
    s.x = particles.x;
    s.v = particles.v;
    s.f = particles.f;
    s.fExt = particles.fExt;
    s.radius = particles.radius;
    s.theta = particles.theta;
    s.omega = particles.omega;
    s.torque = particles.torque;
    s.torqueExt = particles.torqueExt;
    s.xBuild = nlist_.buildPositions();
    s.rBuild = nlist_.buildRadii();
    s.pairs.reserve(nlist_.pairs().size());
    const std::vector<PairEntry>& pe = nlist_.pairs();
    for (std::size_t q = 0; q < pe.size(); ++q)
    {
        const bool have = q < pairResult_.size() && q < pairEnergy_.size();
        s.pairs.push_back
        ({
            pe[q].i, pe[q].j, pe[q].history,
            have ? pairResult_[q].F : Vec2::Zero(),
            have ? pairResult_[q].Ti : 0.0,
            have ? pairResult_[q].Tj : 0.0,
            have ? pairEnergy_[q] : 0.0
        });
    }
    const std::size_t nw = walls.size();
    for (std::size_t r = 0; r < wallOverlap_.size(); ++r)
    {
        if (wallOverlap_[r] != 0.0)
        {
            s.wallContacts.push_back
            ({
                static_cast<int>(r/nw), static_cast<int>(r%nw),
                wallHistory_[r], wallForce_[r], wallEnergy_[r],
                wallOverlap_[r]
            });
        }
    }
    for (const Wall& w : walls)
    {
        s.wallA.push_back(w.a);
        s.wallB.push_back(w.b);
    }
    return s;
}


namespace
{

void requireSize(std::size_t got, std::size_t want, const char* what)
{
    if (got != want)
    {
        throw InputError
        (
            std::string("state does not match the set-up: ") + what + " "
          + std::to_string(got) + " in the state, " + std::to_string(want)
          + " in the set-up"
        );
    }
}

//- Pairs i < j < n in strictly increasing (i, j) order, as built
void checkPairs(const std::vector<SimulationState::PairRecord>& pairs, int n)
{
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
        const auto& p = pairs[k];
        const bool inRange = p.i >= 0 && p.i < p.j && p.j < n;
        const bool ordered =
            k == 0 || pairs[k - 1].i < p.i
         || (pairs[k - 1].i == p.i && pairs[k - 1].j < p.j);
        if (!inRange || !ordered)
        {
            throw InputError
            (
                "state pair " + std::to_string(k) + " (" + std::to_string(p.i)
              + ", " + std::to_string(p.j) + "): needs 0 <= i < j < "
              + std::to_string(n) + " in increasing order"
            );
        }
    }
}

} // namespace


void Simulation::restore(const SimulationState& s)
{
    if (!ready_ || nSetup_ != particles.size()) setup();
    const std::size_t n = particles.size();
    requireSize(s.x.size(), n, "particle count");
    for (const std::size_t m :
        {s.v.size(), s.f.size(), s.fExt.size(), s.xBuild.size(),
         s.radius.size(), s.theta.size(), s.omega.size(), s.torque.size(),
         s.torqueExt.size(), s.rBuild.size()})
    {
        requireSize(m, n, "per-particle values");
    }
    requireSize(s.wallA.size(), walls.size(), "wall count");
    requireSize(s.wallB.size(), walls.size(), "wall count");
    for (std::size_t i = 0; i < n; ++i)
    {
        if (s.radius[i] != particles.radius[i])
        {
            throw InputError
            (
                "state does not match the set-up: particle "
              + std::to_string(i) + " radius " + std::to_string(s.radius[i])
              + " in the state, " + std::to_string(particles.radius[i])
              + " in the set-up"
            );
        }
    }
    checkPairs(s.pairs, static_cast<int>(n));
    const std::size_t nw = walls.size();
    for (const auto& r : s.wallContacts)
    {
        if (r.particle < 0 || std::size_t(r.particle) >= n || r.wall < 0
         || std::size_t(r.wall) >= nw)
        {
            throw InputError
            (
                "state wall contact (particle " + std::to_string(r.particle)
              + ", wall " + std::to_string(r.wall) + ") out of range"
            );
        }
    }

    particles.x = s.x;
    particles.v = s.v;
    particles.f = s.f;
    particles.fExt = s.fExt;
    particles.theta = s.theta;
    particles.omega = s.omega;
    particles.torque = s.torque;
    particles.torqueExt = s.torqueExt;
    for (std::size_t w = 0; w < nw; ++w)
    {
        walls[w].a = s.wallA[w];
        walls[w].b = s.wallB[w];
    }

    std::vector<PairEntry> pairs;
    pairs.reserve(s.pairs.size());
    pairResult_.resize(s.pairs.size());
    pairEnergy_.resize(s.pairs.size());
    for (std::size_t q = 0; q < s.pairs.size(); ++q)
    {
        const auto& p = s.pairs[q];
        pairs.push_back({p.i, p.j, p.history, 0.0, 0.0, 0.0});
        pairResult_[q] = {p.force, p.torqueI, p.torqueJ};
        pairEnergy_[q] = p.energy;
    }
    nlist_.restore(std::move(pairs), s.xBuild, s.rBuild, s.builds, particles);
    dispBound_ = s.dispBound;
    versionAtBuild_ = particles.version;

    wallHistory_.assign(n*nw, ContactHistory{});
    wallForce_.assign(n*nw, Vec2::Zero());
    wallEnergy_.assign(n*nw, 0.0);
    wallOverlap_.assign(n*nw, 0.0);
    for (const auto& r : s.wallContacts)
    {
        const std::size_t k = std::size_t(r.particle)*nw + r.wall;
        wallHistory_[k] = r.history;
        wallForce_[k] = r.force;
        wallEnergy_[k] = r.energy;
        wallOverlap_[k] = r.overlap;
    }
    time_ = s.time;
    steps_ = s.steps;
}

} // namespace dem
