/*---------------------------------------------------------------------------*\
    RunRestart.hpp -- what a checkpoint of lbm::runCase belongs to, and the
    check of run.restartFrom against the case before anything is written.

    A checkpoint records the lattice identity (Simulation::latticeIdentity:
    size, boundaries, collision, tau, Lambda, body force), the case's
    physical scales (caseIdentity: spacing, dt, density, viscosity,
    pressure drop, hydrodynamic factor) and its disks (count, and each
    disk's position, radius, velocity and angular velocity in lattice
    units).  A restart is refused (CaseError) if any of these differ,
    naming the checkpoint, each value that differs and both values, or if
    the checkpoint cannot be read (corrupt, truncated, another format).
    May change: kernel, run.* (maxSteps, intervals, steady-state
    criteria), output.*.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Simulation.hpp"
#include "io/CaseConfig.hpp"
#include "io/CheckpointFile.hpp"
#include "io/UnitConverter.hpp"

#include <string>
#include <vector>

namespace lbm
{
namespace run
{

//- The case values a checkpoint records besides the lattice identity
CheckpointIdentity caseIdentity(const CaseConfig& c,
                                const UnitConverter& units);

//- "disk count: checkpoint 0, case 3", "disk 2 radius (lattice units):
//  checkpoint 5.1, case 5", ... for each difference of the disks' geometry
//  and prescribed motion (forces are state, not identity)
std::vector<std::string> diskDifferences(const std::vector<Disk>& checkpoint,
                                         const std::vector<Disk>& expected);

//- Read c.restartFrom (readCheckpointInfo) and check it belongs to this
//  case: sim is the case's fresh simulation (its lattice and disks),
//  caseId from caseIdentity.  Throws CaseError naming run.restartFrom and
//  the file, with every difference (or the read error)
CheckpointInfo checkRestart(const CaseConfig& c, const Simulation& sim,
                            const CheckpointIdentity& caseId);

} // namespace run
} // namespace lbm
