/*---------------------------------------------------------------------------*\
Class
    dem::PackingRequest, dem::Packing, makePacking()

Description
    Packing generation, deterministic for a seed (own uniform deviates from
    std::mt19937_64, no implementation-defined distributions, fixed
    reduction order in the DEM, so the same seed gives bit-identical output
    on any thread count).

    compaction  (isotropic compaction by radius growth)
        N disks at uniform random positions with radii scaled by s0 grow
        linearly to their final size in a hot elastic frictionless gas
        (Lubachevsky-Stillinger-like: zero net momentum, r.m.s. speed held
        by rescaling, repulsive-only linear contacts) whose collisions keep
        the density uniform; then the gas is stopped and damped until the
        largest overlap is below overlapTolerance * d.
        Periodic directions are periodic, others are closed by half-plane
        walls on the box edges (the seed's case: periodic in y, walls at
        x = 0 and x = L).
    deposition  (gravity deposition into a box)
        Disks start on a loose random lattice above the box, fall under
        gravity with friction into the box (walls at the bottom and on
        non-periodic sides) and settle until at rest: undamped until the
        top row has had the time to fall, then with a background damping
        (rate 4 / fall time) that stops the disks contacts alone cannot (a
        disk rolling on the floor keeps its speed without rolling
        resistance); at rest when every disk is slower than
        1e-5 sqrt(g d_min), within maxSettleFallTimes fall times, and the
        largest overlap must be within overlapTolerance.

    Porosity can be computed on a hydrodynamic diameter d_h = f d (the
    seed's convention f = 0.85, validation/seedTable1/README.md):
        eps_h = 1 - sum(pi (f d)^2 / 4) / A.
    Given a target porosity and a diameter the count is N = round(...);
    given a target porosity and a count the diameter is solved exactly.
    Targets that need a real solid fraction above the hexagonal limit
    pi/(2 sqrt 3) = 0.9069, or that jam before reaching the final size, are
    reported as unreachable (UnreachableTarget), as is a stage that does not
    converge within its limit (relaxation steps, settling time).  Counts
    beyond int and requests beyond the machine's memory are refused before
    anything is allocated (InputError).

SourceFiles
    Packing.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "neighbour/Domain.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dem
{

//- Thrown when a packing target cannot be reached (message says why)
class UnreachableTarget : public InputError
{
public:
    using InputError::InputError;
};


struct PackingRequest
{
    enum class Method { compaction, deposition };

    Method method = Method::compaction;
    //- box; periodic flags as wanted, other sides get walls
    Domain box;
    //- number of disks (0: from targetPorosity and diameter)
    int count = 0;
    //- disk diameter [m] (<= 0: from targetPorosity and count)
    double diameter = 0.0;
    //- relative uniform spread of diameters (0: monodisperse)
    double diameterSpread = 0.0;
    //- target porosity on the hydrodynamic diameter (< 0: not given)
    double targetPorosity = -1.0;
    //- hydrodynamic diameter factor f (d_h = f d) for porosity
    double hydroFactor = 1.0;
    std::uint64_t seed = 1;
    //- largest overlap accepted in the result, relative to d
    double overlapTolerance = 1e-4;
    //- deposition: sliding friction coefficient
    double friction = 0.5;
    //- deposition: rolling friction coefficient mu_r (ContactLaw): without
    //  it a disk on the floor rolls for ever and an arch over a gap creeps
    //  open at a speed the damping only lowers
    double rollingFriction = 0.02;
    //- deposition: gravity [m/s^2]
    double gravity = 9.81;
    //- compaction: r.m.s. speed of the growing gas, in d_min per t_c
    double growthSpeed = 0.2;
    //- compaction: growth steps (<= 0: five box crossings at the gas
    //  speed, at least 4000)
    long growthSteps = 0;
    //- compaction: maximum relaxation steps after growth
    long maxRelaxSteps = 400000;
    //- deposition: simulated-time limit of the settling, in fall times
    //  (the free-fall time from the top of the initial lattice)
    double maxSettleFallTimes = 50.0;
    //- progress messages (optional)
    std::function<void(const std::string&)> log;
    //- progress lines of long stages (optional; PackingProgress.hpp), at
    //  most one every progressInterval seconds of wall time
    std::function<void(const std::string&)> progress;
    double progressInterval = 5.0;
};


struct Packing
{
    std::vector<Vec2> x;
    std::vector<double> d;
    Domain box;
    //- porosity on the real diameter and on the hydrodynamic diameter
    double porosity = 0.0;
    double hydroPorosity = 0.0;
    double hydroFactor = 1.0;
    //- largest overlap / smaller diameter
    double maxOverlap = 0.0;
    long steps = 0;
    std::uint64_t seed = 0;
    std::string method;
};


//- Porosity 1 - sum pi (f d)^2/4 / area
double porosity(const std::vector<double>& d, double area, double f = 1.0);

//- Resolve count/diameter from the target porosity; validates the request
//  (InputError for bad values, UnreachableTarget for impossible targets)
PackingRequest resolveRequest(const PackingRequest& req);

//- Bytes a packing of the resolved request needs at its peak, per disk
//  and in all (an estimate from the data structures: particle state, the
//  neighbour pairs with their contact history, contact forces, wall
//  contacts, the packing's own arrays)
double packingBytesPerDisk(const PackingRequest& resolved);
double packingBytes(const PackingRequest& resolved);

//- Empty if the resolved request fits the machine's memory
//  (io::physicalMemoryBytes), else "needs about X GiB ..., more than this
//  machine's Y GiB" for the caller to prefix with what set the count
std::string memoryShortfall(const PackingRequest& resolved);

//- Generate a packing: resolveRequest, then InputError if memoryShortfall,
//  then the method
Packing makePacking(const PackingRequest& req);

//- Largest overlap / smaller diameter of a packing (brute-force free:
//  linked cells)
double maxRelativeOverlap
(
    const std::vector<Vec2>& x, const std::vector<double>& d,
    const Domain& box
);

//- Write "x,y,d" CSV (metres, 17 significant digits)
void writeCsv(const std::string& file, const Packing& p);

//- Read a CSV with at least the columns x, y, d (any order, header row;
//  io::readCsvFile); InputError naming the file and line
void readCsv
(
    const std::string& file, std::vector<Vec2>& x, std::vector<double>& d
);

} // namespace dem
