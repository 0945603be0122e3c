/*---------------------------------------------------------------------------*\
    RunLoop.hpp -- the time loop of lbm::runCase: steps in checks of
    c.checkInterval, each check measuring forces and fluxes, stopping on a
    non-finite state, warning once above maxMach, feeding the steady-state
    monitor, writing a time-series row, a progress line, fields and
    checkpoints at their intervals.
\*---------------------------------------------------------------------------*/
#pragma once

#include "io/CaseConfig.hpp"
#include "io/SteadyState.hpp"
#include "io/UnitConverter.hpp"
#include "run/RunOutput.hpp"
#include "run/TimeSeries.hpp"

#include <functional>
#include <iosfwd>
#include <string>

namespace lbm
{

class Simulation;

namespace run
{

//- The monitor's memory as JSON, stored in the checkpoint (doubles with
//  round-trip precision: restored bitwise)
std::string monitorState(const SteadyState& monitor);

//- Restore what monitorState wrote
void restoreMonitor(SteadyState& monitor, const std::string& state);

//- Step sim to c.maxSteps or steady state; ts receives the rows, log the
//  progress lines and warnings, checkpoint() is called at its interval
LoopEnd runLoop(Simulation& sim, const CaseConfig& c,
                const UnitConverter& units, SteadyState& monitor,
                TimeSeries& ts, FieldOutput& fields,
                const std::function<void()>& checkpoint, std::ostream& log);

} // namespace run
} // namespace lbm
