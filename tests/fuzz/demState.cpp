/*---------------------------------------------------------------------------*\
    demState.cpp -- fuzz harness: the DEM state reader of cfdDemFoam2D's
    restart (dem::readState, src/dem/io/StateFile.hpp) and
    Simulation::restore.  The fuzzed text is split at lines "%%" into the
    folder's state.csv, particles.csv, pairs.csv, wallContacts.csv and
    walls.csv (a missing part: a missing file); if readState accepts the
    folder, the state is restored into a 3-disk set-up (periodic in x, a
    floor) and 5 steps are run, as the restarted solver would.

    dem::InputError is the expected refusal; anything else escaping, a
    crash or a sanitizer report is a finding.

    Seed: CFDDEM_FUZZ_WRITE_SEED=<file> writes the state of the set-up after
    20 steps, in this format, to <file> and exits.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "Simulation.hpp"
#include "io/StateFile.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{

const char* const parts[] =
    {"state.csv", "particles.csv", "pairs.csv", "wallContacts.csv", "walls.csv"};

void setUp(dem::Simulation& sim)
{
    sim.domain.lo = dem::Vec2(0.0, 0.0);
    sim.domain.hi = dem::Vec2(0.01, 0.01);
    sim.domain.periodicX = true;
    sim.gravity = dem::Vec2(0.0, -9.81);
    // in contact with each other and the floor: pair and wall histories
    sim.particles.add(dem::Vec2(0.002, 0.00099), 2e-3, 2500.0);
    sim.particles.add(dem::Vec2(0.00399, 0.00099), 2e-3, 2500.0);
    sim.particles.add
    (
        dem::Vec2(0.003, 0.0024), 1.5e-3, 2500.0, 0, dem::Vec2(0.01, 0), 3.0
    );
    sim.materials.set
    (
        0,
        dem::ContactLaw::linearFromCollisionTime
        (
            1e-4, 0.5, 0.5*sim.particles.mass[2], 0.4
        )
    );
    sim.walls.push_back(dem::Wall::halfPlane(dem::Vec2(0, 0), dem::Vec2(0, 1)));
    sim.dt = 2e-6;
}

//- The folder's files joined at "%%" lines (the seed)
std::string joined(const std::string& dir)
{
    std::string out;
    for (const char* p : parts)
    {
        std::ifstream in(dir + "/" + p);
        std::stringstream ss;
        ss << in.rdbuf();
        if (!out.empty()) out += "%%\n";
        out += ss.str();
    }
    return out;
}

} // namespace


extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    if (const char* seed = std::getenv("CFDDEM_FUZZ_WRITE_SEED"))
    {
        dem::Simulation sim;
        setUp(sim);
        for (int k = 0; k < 20; ++k) sim.step();
        const std::string dir = fuzz::tempDir().file("seed");
        dem::writeState(dir, sim.state(), {{"lastForce", 1.0}});
        std::ofstream(seed, std::ios::binary) << joined(dir);
        std::exit(0);
    }
    return 0;
}


extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string dir = fuzz::tempDir().file("state");
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    std::filesystem::create_directories(dir);
    const std::string text = fuzz::text(data, size);
    std::size_t begin = 0;
    for (const char* p : parts)
    {
        if (begin > text.size()) break;
        std::size_t end = text.find("%%\n", begin);
        while (end != std::string::npos && end != 0 && text[end - 1] != '\n')
        {
            end = text.find("%%\n", end + 1);
        }
        const std::size_t stop = end == std::string::npos ? text.size() : end;
        std::ofstream(dir + "/" + p, std::ios::binary) << text.substr(begin, stop - begin);
        begin = end == std::string::npos ? text.size() + 1 : end + 3;
    }
    try
    {
        const dem::SimulationState s = dem::readState(dir);
        dem::Simulation sim;
        setUp(sim);
        sim.setup();
        sim.restore(s);
        for (int k = 0; k < 5; ++k) sim.step();
    }
    catch (const dem::InputError&)
    {
    }
    return 0;
}
