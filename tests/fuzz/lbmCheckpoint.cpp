/*---------------------------------------------------------------------------*\
    lbmCheckpoint.cpp -- fuzz harness: the lbmImb2D checkpoint reader
    (lbm::Simulation::readCheckpoint, from a file in the temporary
    directory, into a small 8 x 6 TRT lattice) and the steady-state
    monitor's record it carries (lbm::run::restoreMonitor), as
    lbm::runCase restarts.  std::runtime_error (the reader's refusal:
    missing, foreign, truncated, other setup), the monitor's
    invalid_argument and nlohmann::json's errors are expected; anything
    else, a crash or a sanitizer report is a finding.

    Seed: CFDDEM_FUZZ_WRITE_SEED=<file> makes the harness write a valid
    checkpoint of its lattice (a disk, 20 steps) to <file> and exit.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "Simulation.hpp"
#include "io/SteadyState.hpp"
#include "run/RunLoop.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <stdexcept>

namespace
{

lbm::LatticeSetup setup()
{
    lbm::LatticeSetup s;
    s.grid = lbm::Grid{8, 6};
    s.collision = "TRT";
    s.tau = 0.7;
    s.gx = 1e-6;
    return s;
}

std::vector<lbm::Disk> disks()
{
    std::vector<lbm::Disk> d(1);
    d[0].x = 4.2;
    d[0].y = 3.1;
    d[0].r = 1.6;
    d[0].vx = 1e-3;
    return d;
}

lbm::SteadyState monitor()
{
    return lbm::SteadyState(5, 1e-6, 2);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    if (const char* out = std::getenv("CFDDEM_FUZZ_WRITE_SEED"))
    {
        lbm::Simulation sim(setup(), disks());
        lbm::SteadyState m = monitor();
        for (int t = 0; t < 20; ++t)
        {
            sim.step();
            m.feed({1.0 + 0.01 * t, 2.0});
        }
        sim.writeCheckpoint(out, lbm::run::monitorState(m));
        std::exit(0);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static lbm::Simulation sim(setup());
    const std::string path = fuzz::writeTemp("checkpoint.bin", fuzz::text(data, size));
    std::string extra;
    try
    {
        sim.readCheckpoint(path, &extra);
    }
    catch (const std::runtime_error&)
    {
        return 0;
    }
    try
    {
        lbm::SteadyState m = monitor();
        lbm::run::restoreMonitor(m, extra);
    }
    catch (const std::invalid_argument&)
    {
    }
    catch (const nlohmann::json::exception&)
    {
    }
    return 0;
}
