// Physical-unit driver of a case (CaseRunner.hpp): set-up (run/RunSetup),
// the time loop (run/RunLoop) and the outputs (run/RunOutput)
#include "CaseRunner.hpp"

#include "Simulation.hpp"
#include "io/SteadyState.hpp"
#include "io/UnitConverter.hpp"
#include "run/RunLoop.hpp"
#include "run/RunOutput.hpp"
#include "run/RunSetup.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>

namespace lbm
{

long firstNonFiniteCell(const Simulation& sim)
{
    for (std::size_t n = 0; n < sim.grid().size(); ++n)
    {
        if
        (
            !std::isfinite(sim.rho()[n]) || !std::isfinite(sim.ux()[n])
         || !std::isfinite(sim.uy()[n])
        )
        {
            return static_cast<long>(n);
        }
    }
    return -1;
}


double maxSpeed(const Simulation& sim)
{
    double m = 0.0;
    for (std::size_t n = 0; n < sim.grid().size(); ++n)
    {
        m = std::max(m, std::hypot(sim.ux()[n], sim.uy()[n]));
    }
    return m;
}


PhysicalInput physicalInput(const CaseConfig& c)
{
    PhysicalInput pin;
    pin.h = c.spacing;
    pin.rho = c.density;
    pin.nu = c.kinematicViscosity;
    pin.pressureDrop = c.pressureDrop;
    pin.velocityEstimate = c.velocityEstimate;
    pin.tauMax = c.tauMax;
    pin.maxDensityVariation = c.maxDensityVariation;
    pin.maxMach = c.maxMach;
    pin.tau = c.tau;
    return pin;
}


RunResult runCase(const CaseConfig& c, std::ostream& log)
{
    const auto wall0 = std::chrono::steady_clock::now();
    for (const std::string& w : c.warnings)
    {
        log << "Warning: " << w << "\n";
    }
    const PhysicalInput pin = physicalInput(c);
    const UnitConverter units(pin);
    log << units.report() << std::flush;

    const LatticeSetup s = run::latticeSetup(c, units);
    const run::Packing pk = run::packing(c, units);
    Simulation sim(s, pk.disks);
    // The steady-state monitor's memory, stored in the checkpoint (JSON)
    std::string runnerState;
    const bool restarted = !c.restartFrom.empty();
    if (restarted)
    {
        sim.readCheckpoint(c.restartFrom, &runnerState);
        if (sim.stepCount() >= c.maxSteps)
        {
            // refused before any output is opened: the finished run's stays
            throw CaseError("run.restartFrom: " + c.restartFrom + " is at step "
                + std::to_string(sim.stepCount()) + ", which run.maxSteps = "
                + std::to_string(c.maxSteps) + " has reached: nothing to"
                " continue (raise run.maxSteps to run on)");
        }
        log << "Restarted from " << c.restartFrom << " at step "
            << sim.stepCount() << "\n";
    }
    const double porosityLattice = run::latticePorosity(sim);
    run::logSetup(log, c, s, pk, porosityLattice, units);

    const std::string dir = run::outputDir(c);
    std::filesystem::create_directories(dir);
    run::writeParticles(dir, c);
    const long restartStep = sim.stepCount();
    std::ofstream ts = run::openTimeSeries(dir, restarted, restartStep);
    run::FieldOutput fields(c, units, sim, dir, restarted, restartStep);
    SteadyState monitor(c.steadyWindow, c.steadyTolerance, 2);
    if (!runnerState.empty())
    {
        run::restoreMonitor(monitor, runnerState);
    }
    auto checkpoint = [&]()
    {
        sim.writeCheckpoint(dir + "/checkpoint.bin",
                            run::monitorState(monitor));
    };

    const run::LoopEnd end =
        run::runLoop(sim, c, units, monitor, ts, fields, checkpoint, log);
    if (end.status != "diverged")
    {
        checkpoint();
    }
    if (c.fieldsInterval == 0 || fields.lastGoodStep() % c.fieldsInterval != 0
        || end.status == "diverged")
    {
        fields.write(sim);
    }
    run::writeParticleForces(dir, c, units, sim);

    const double wall = std::chrono::duration<double>
        (std::chrono::steady_clock::now() - wall0).count();
    const run::RunRecord r{restartStep, wall, pk.solidArea, pk.meanDiameter,
                           pk.porosity, porosityLattice};
    const RunResult res = run::writeSummary(dir, c, units, sim, end, r);
    log << "Finished (" << res.status << ") after " << res.steps
        << " steps, " << run::humanSeconds(wall) << ": total force "
        << res.totalForce << " N/m, A dP = " << res.AdP << " N/m, ratio "
        << (res.AdP > 0 ? res.totalForce / res.AdP : 0.0) << "\nSummary: "
        << res.summaryFile << "\n";
    return res;
}

} // namespace lbm
