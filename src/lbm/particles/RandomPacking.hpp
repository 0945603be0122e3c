/*---------------------------------------------------------------------------*\
    RandomPacking.hpp -- random sequential addition (RSA) of equal,
    non-overlapping disks in a rectangle, deterministic for a given seed.

    Centres are drawn uniformly (periodic directions wrap, others keep the
    disk at least `margin` inside the edges) and accepted if the gap to
    every accepted disk (minimum image in periodic directions) is at least
    minGap.  RSA of equal disks jams at an area fraction of about 0.547
    (Hinrichsen, Feder & Jossang, J. Stat. Phys. 44 (1986) 793) and slows
    down well before, so dense packings such as the seed's porosity-0.53
    sample (332 disks of 2 mm in 8 x 2 cm, area fraction 0.65 with the real
    diameter) are unreachable: the generator then throws, saying how many
    disks it placed, and such packings must come from a file (a DEM
    compaction).  The random numbers are mt19937_64 mapped to [0, 1) by
    the top 53 bits, so a seed gives the same packing on every platform.
    Plain parameters in, particles out: the case reader (io/CaseConfig)
    turns its keys into a RandomPackingInput and calls this, never the
    other way round.
\*---------------------------------------------------------------------------*/
#pragma once

#include "particles/ParticleInput.hpp"

#include <cstdint>
#include <vector>

namespace lbm
{

struct RandomPackingInput
{
    double lengthX = 0.0;
    double lengthY = 0.0;
    double diameter = 0.0;
    long count = 0;
    std::uint64_t seed = 1;
    bool periodicX = false;
    bool periodicY = true;
    //- Distance kept from non-periodic edges, beyond the radius [m]
    double margin = 0.0;
    //- Smallest surface gap between disks [m]
    double minGap = 0.0;
    //- Attempts per disk before giving up
    long attemptsPerDisk = 20000;
};

//- Throws CaseError (io/CaseError.hpp) when the count cannot be reached
std::vector<ParticleInput> randomPacking(const RandomPackingInput& in);

} // namespace lbm
