/*---------------------------------------------------------------------------*\
Class
    dem::NeighbourList

Description
    Verlet neighbour list built with a linked-cell grid: pairs (i < j) with
    |x_ij| < r_i + r_j + skin (minimum image across periodic edges).  The
    list is rebuilt when a particle has moved (or grown) by more than half
    the skin since the last build, so no contact is ever missed; contact
    history is carried over to the new list.  Work per build and per step
    is O(N).  Pairs are sorted by (i, j), so the force loop (blocks of
    particles owning contiguous pair ranges, see Simulation::forces) sums
    forces in a fixed order: results are bitwise independent of the number
    of threads.

    bruteForcePairs() is the O(N^2) reference used by the tests.

SourceFiles
    NeighbourList.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "contact/ContactLaw.hpp"
#include "neighbour/Domain.hpp"
#include "particles/ParticleSet.hpp"

#include <utility>
#include <vector>

namespace dem
{

struct PairEntry
{
    int i;
    int j;
    ContactHistory history;
    //- pair constants (refreshed when masses/radii change):
    //  m* (fixed particles have infinite mass), sqrt(m*), R*
    double meff = 0.0;
    double sqrtMeff = 0.0;
    double reff = 0.0;
};


class NeighbourList
{
public:
    explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

    void setSkin(double s) { skin_ = s; }
    double skin() const { return skin_; }

    //- True if any particle moved or grew by more than skin/2 since the
    //  last build (or the particle count changed / never built)
    bool needsRebuild(const ParticleSet& p, const Domain& dom) const;

    //- Largest displacement of a particle since the last build
    double maxDisplacement(const ParticleSet& p, const Domain& dom) const;

    //- Build with linked cells, keeping the history of surviving pairs
    void build(const ParticleSet& p, const Domain& dom);

    const std::vector<PairEntry>& pairs() const { return pairs_; }
    std::vector<PairEntry>& pairs() { return pairs_; }

    //- Number of builds so far
    long builds() const { return nBuilds_; }

    //- Recompute the pair constants (m*, sqrt m*, R*) from the particles
    void updatePairConstants(const ParticleSet& p);

    //- Particle-set version the pair constants were computed for
    std::uint64_t constantsVersion() const { return constVersion_; }

    //- Drop all pairs and history
    void clear();

    //- Positions and radii at the last build (checkpoints)
    const std::vector<Vec2>& buildPositions() const { return xBuild_; }
    const std::vector<double>& buildRadii() const { return rBuild_; }

    //- Put back a list saved from pairs(), buildPositions(), buildRadii()
    //  and builds() (a checkpoint), with the pair constants recomputed
    void restore
    (
        std::vector<PairEntry> pairs,
        std::vector<Vec2> xBuild,
        std::vector<double> rBuild,
        long builds,
        const ParticleSet& p
    );

private:
    double skin_;
    std::vector<PairEntry> pairs_;
    std::vector<Vec2> xBuild_;
    std::vector<double> rBuild_;
    long nBuilds_ = 0;
    std::uint64_t constVersion_ = 0;
};


//- Candidate pairs (i < j, sorted) from a linked-cell grid
std::vector<std::pair<int, int>> linkedCellPairs
(
    const ParticleSet& p, const Domain& dom, double skin
);

//- The O(N^2) reference: all pairs (i < j, sorted) within r_i + r_j + skin
std::vector<std::pair<int, int>> bruteForcePairs
(
    const ParticleSet& p, const Domain& dom, double skin
);

} // namespace dem
