/*---------------------------------------------------------------------------*\
    lbmCheckpoint.cpp -- fuzz harness: the lbmImb2D checkpoint reader on
    the fuzzed bytes: lbm::readCheckpointInfo (the bounded reader of
    io/CheckpointFile.hpp) from memory, then, if it accepts them, the whole
    restart as lbm::runCase does it: Simulation::readCheckpoint from a file
    in the temporary directory into a small 8 x 6 TRT lattice and
    lbm::run::restoreMonitor on the record it carries.

    The first byte is a switch, the rest is the file: when the first byte
    is odd the harness writes the true size and CRC-32 into the file
    first, so that mutations reach the sections behind the checksum.

    CheckpointError (and the std::runtime_error it derives from), the
    monitor's invalid_argument and nlohmann::json's errors are expected;
    anything else, a crash or a sanitizer report is a finding.

    Seed: CFDDEM_FUZZ_WRITE_SEED=<file> makes the harness write a valid
    checkpoint of its lattice (a disk, 20 steps), led by the switch byte 0,
    to <file> and exit.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "Simulation.hpp"
#include "io/CheckpointFile.hpp"
#include "io/SteadyState.hpp"
#include "run/RunLoop.hpp"

#include <boost/crc.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <cstring>
#include <sstream>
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

//- The size field (bytes 8-15) and the CRC-32 of all but the last 4 bytes
//  (the format of io/CheckpointFile.hpp), made true
void fixSizeAndChecksum(std::string& f)
{
    if (f.size() < 20)
    {
        return;
    }
    const std::uint64_t size = f.size();
    std::memcpy(&f[8], &size, sizeof size);
    boost::crc_32_type crc;
    crc.process_bytes(f.data(), f.size() - 4);
    const std::uint32_t c = crc.checksum();
    std::memcpy(&f[f.size() - 4], &c, sizeof c);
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
        const std::string tmp = fuzz::tempDir().file("seed.chk");
        sim.writeCheckpoint(tmp, lbm::run::monitorState(m));
        std::ifstream in(tmp, std::ios::binary);
        std::ofstream(out, std::ios::binary) << '\0' << in.rdbuf();
        std::exit(0);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
    {
        return 0;
    }
    std::string file = fuzz::text(data + 1, size - 1);
    if (data[0] & 1)
    {
        fixSizeAndChecksum(file);
    }
    try
    {
        std::istringstream in(file);
        lbm::readCheckpointInfo(in, "fuzz.chk");
    }
    catch (const lbm::CheckpointError&)
    {
        return 0;
    }
    static lbm::Simulation sim(setup());
    std::string extra;
    try
    {
        sim.readCheckpoint(fuzz::writeTemp("checkpoint.bin", file), &extra);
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
