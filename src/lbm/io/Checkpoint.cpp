/*---------------------------------------------------------------------------*\
    Checkpoint.cpp -- checkpoint and restart of a Simulation
    (writeCheckpoint, readCheckpoint, restoreCheckpoint, latticeIdentity)
    over the format of io/CheckpointFile.hpp.
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"

#include "io/CheckpointFile.hpp"

#include <string>

namespace lbm
{

namespace
{

std::string boundaryXName(BoundaryX b)
{
    return b == BoundaryX::periodic ? "periodic" : "pressure";
}

std::string boundaryYName(BoundaryY b)
{
    return b == BoundaryY::periodic ? "periodic" : "wall";
}

} // namespace


CheckpointIdentity Simulation::latticeIdentity() const
{
    const LatticeSetup& s = setup_;
    return {
        {"lattice nx", std::to_string(grid_.nx)},
        {"lattice ny", std::to_string(grid_.ny)},
        {"boundary x", boundaryXName(s.bc.x)},
        {"boundary y", boundaryYName(s.bc.y)},
        {"inlet density (lattice)", roundTrip(s.bc.rhoIn)},
        {"outlet density (lattice)", roundTrip(s.bc.rhoOut)},
        {"collision", s.collision},
        {"tau", roundTrip(s.tau)},
        {"magic parameter", roundTrip(s.Lambda)},
        {"body force x (lattice)", roundTrip(s.gx)},
        {"body force y (lattice)", roundTrip(s.gy)},
        {"body force on", s.forceWeighting == ForceWeighting::fluid
            ? "fluid" : "mixture"}};
}


void Simulation::writeCheckpoint(const std::string& path,
                                 const std::string& extra,
                                 const CheckpointIdentity& caseIdentity) const
{
    reduceForces();
    CheckpointInfo info;
    info.step = step_;
    info.nx = grid_.nx;
    info.ny = grid_.ny;
    // The populations are stored in the natural layout, so pull and AA
    // runs read each other's checkpoints; an AA run in the swapped layout
    // records that and is restored into it (the same sequence of sweeps)
    info.swapped = swapped_;
    info.identity = latticeIdentity();
    info.identity.insert(info.identity.end(), caseIdentity.begin(),
                         caseIdentity.end());
    info.disks = disks_;
    info.extra = extra;
    const bool wasSwapped = swapped_;
    naturalLayout();
    writeCheckpointFile(path, info, pdf_.src(0));
    if (wasSwapped)
    {
        permuteLayout(true);
        swapped_ = true;
    }
}


void Simulation::restoreCheckpoint(const CheckpointInfo& info)
{
    const CheckpointIdentity mine = latticeIdentity();
    CheckpointIdentity theirs;
    for (const auto& kv : info.identity)
    {
        for (const auto& m : mine)
        {
            if (m.first == kv.first) { theirs.push_back(kv); }
        }
    }
    const std::vector<std::string> diff = identityDifferences(theirs, mine);
    if (!diff.empty() || info.nx != grid_.nx || info.ny != grid_.ny)
    {
        std::string msg = "checkpoint " + info.path
            + " was written by a different lattice set-up:";
        for (const std::string& d : diff) { msg += "\n  " + d; }
        throw CheckpointError(msg);
    }
    // Every population is overwritten: the current layout does not matter
    swapped_ = false;
    readCheckpointPopulations(info, pdf_.src(0));
    setDisks(info.disks, true);
    step_ = info.step;
    if (info.swapped && setup_.kernel == Kernel::AA)
    {
        permuteLayout(true);
        swapped_ = true;
    }
}


void Simulation::readCheckpoint(const std::string& path, std::string* extra)
{
    const CheckpointInfo info = readCheckpointInfo(path);
    restoreCheckpoint(info);
    if (extra) { *extra = info.extra; }
}

} // namespace lbm
