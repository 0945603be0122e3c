/*---------------------------------------------------------------------------*\
Class
    dem::Simulation

Description
    The DEM world: particles, domain (periodic or not), walls, contact laws
    per material pair, gravity, neighbour list and the velocity-Verlet time
    loop.  Loops only gather inputs for the pure contact kernel
    (contactForce) and scatter its outputs.

    Force evaluation is OpenMP-parallel without races: the particles are
    split into a fixed number of contiguous blocks (set by the system
    size, not the thread count); each block's thread evaluates the pairs
    whose first particle it owns and adds those lying inside the block
    directly, the pairs reaching into a later block are added afterwards
    in block and pair order.  Every particle sums the same terms in the
    same order for any number of threads: results are bitwise identical
    (tests/dem/TestParallel.cpp).

    Coupling interface: ParticleSet::fExt/torqueExt (persistent external
    force and torque), forceHook (called before every force evaluation, e.g.
    to update a velocity-dependent drag at each sub-step), advance(interval)
    to sub-cycle inside a fluid step, and read access to the particle state.

    Time step: setup() compares dt with the smallest collision time t_c of
    the contact laws in use (lightest particles; Hertz at impactSpeed).
    Above warnFraction t_c (default 1/20, ~20 steps per contact) it warns,
    above refuseFraction t_c (default 1/8) it throws.

    The force loop (Simulation.cpp: forces() and its phases) gathers one
    pair through contact/PairContact.hpp and one particle's walls through
    walls/WallContact.hpp, both inlined.

SourceFiles
    Simulation.cpp
    SimulationState.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "contact/ContactLaw.hpp"
#include "neighbour/Domain.hpp"
#include "neighbour/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "SimulationState.hpp"
#include "walls/Wall.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dem
{

struct PairContact;
struct WallContact;

struct TimeStepPolicy
{
    //- warn when dt > warnFraction * t_c
    double warnFraction = 1.0/20.0;
    //- refuse (InputError) when dt > refuseFraction * t_c
    double refuseFraction = 1.0/8.0;
};


class Simulation
{
public:
    ParticleSet particles;
    Domain domain;
    std::vector<Wall> walls;
    MaterialTable materials;
    Vec2 gravity = Vec2::Zero();
    //- time step [s]
    double dt = 0.0;
    //- background viscous damping rate [1/s] (F -= c m v, T -= c I omega);
    //  0 for physical runs, used by packing relaxation
    double viscousDamping = 0.0;
    //- impact speed used for the Hertz collision time [m/s]
    double impactSpeed = 1.0;
    TimeStepPolicy timeStepPolicy;
    //- Verlet skin [m]; <= 0: 0.1 * smallest diameter at setup()
    double skin = 0.0;
    //- called before each force evaluation (may set fExt/torqueExt)
    std::function<void(Simulation&)> forceHook;
    //- where warnings go (default: std::cerr)
    std::function<void(const std::string&)> warn;

    //- Validate, build the neighbour list and compute initial forces.
    //  Called by step() when needed; call again after adding particles.
    void setup();

    //- One velocity-Verlet step
    void step();

    //- Sub-cycle over a time interval (e.g. one fluid step) with
    //  n = ceil(interval/dt) steps of interval/n; returns n
    int advance(double interval);

    //- Smallest collision time of the laws in use [s]
    double minCollisionTime() const;

    double time() const { return time_; }
    long steps() const { return steps_; }
    const NeighbourList& neighbours() const { return nlist_; }

    //- Energies [J]
    double kineticEnergy() const { return particles.kineticEnergy(); }
    double elasticEnergy() const;
    double gravitationalEnergy() const;

    //- Sum of all particle-particle contact forces on the particles
    //  (zero by Newton's third law)
    Vec2 sumContactForces() const;
    //- Sum of |contact force| over pairs (scale for round-off checks)
    double sumAbsContactForces() const;
    //- Force exerted by the particles on wall w [N]
    Vec2 wallForce(std::size_t w) const;
    //- Number of particle-particle contacts (overlap > 0)
    int contactCount() const;
    //- Largest overlap / smaller radius over pairs and wall contacts
    double maxRelativeOverlap() const;

    //- Force on particle i of pair q (index in neighbours().pairs())
    const Vec2& pairForce(int q) const { return pairResult_[q].F; }

    //- Recompute forces now (after changing state by hand)
    void computeForces();

    //- The dynamic state, for a checkpoint (SimulationState.cpp)
    SimulationState state() const;

    //- Continue from a state taken by state() on the same set-up (same
    //  particles, radii and walls; sets up first if needed): the run goes
    //  on bitwise as the one the state was taken from.  Throws InputError
    //  naming what does not match.
    void restore(const SimulationState& s);

private:
    //- Law index of every material pair in use (walls included); throws
    //  InputError naming a pair without a law
    void buildLawTable();
    void checkTimeStep();
    //- computeForces(), with kick: and the second half kick of velocity
    //  Verlet applied to each particle as soon as its force is complete
    void forces(bool kick);
    //- The pieces of forces() (Simulation.cpp): split the particles and
    //  pairs into force blocks, returns their number
    int splitForceBlocks(int np);
    //- pair contacts of block b, scattered unless they cross blocks
    template<class Plain>
    void pairBlock(const PairContact& pairs, Plain plain, int b);
    //- scatter of the pairs crossing blocks, in block and pair order
    void scatterCrossingPairs(int nb);
    //- all phases; orphaned OpenMP worksharing (inside or outside a team)
    void forcePhases
    (
        const PairContact& pairs, const WallContact& wallContacts, int nb,
        bool kick
    );

    NeighbourList nlist_;
    double dispBound_ = 0.0;
    std::uint64_t versionAtBuild_ = 0;
    bool ready_ = false;
    std::size_t nSetup_ = 0;
    double time_ = 0.0;
    long steps_ = 0;
    std::vector<int> lawTable_;    // nMat*nMat -> law index (-1 = none)
    int nMat_ = 0;
    //- per pair: force on i, torques on i and j (one 32-byte record, so
    //  the gather loop reads one cache line per pair)
    struct PairResult
    {
        Vec2 F;
        double Ti;
        double Tj;
    };
    std::vector<PairResult> pairResult_;
    //- force blocks for large systems (see splitForceBlocks)
    static constexpr int forceBlocks = 4;
    std::vector<int> blockStart_, pairStart_;
    //- per block: pairs reaching into a later block (own cache lines)
    struct alignas(64) Crossing
    {
        std::vector<int> pairs;
    };
    std::vector<Crossing> crossing_;
    std::vector<double> pairEnergy_;
    std::vector<ContactHistory> wallHistory_;
    std::vector<Vec2> wallForce_;
    std::vector<double> wallEnergy_, wallOverlap_;
};

} // namespace dem
