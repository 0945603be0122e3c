/*---------------------------------------------------------------------------*\
    TestRestartCase.cpp -- run.restartFrom against its case (run/RunRestart,
    run/TimeSeries): a checkpoint of another particle file (fewer, more,
    moved or resized disks, or none) or of other case parameters, and a
    corrupt or truncated checkpoint, are refused with what differs before
    any output is touched; the time series of a killed run (later rows,
    garbage, a partial last line) is trimmed to the checkpoint, so the
    continued series equals the uninterrupted run's bitwise; a kill -9 of
    lbmImb2D leaves every row up to its last checkpoint on disk.
\*---------------------------------------------------------------------------*/
#include "CaseRunner.hpp"
#include "io/CaseConfig.hpp"
#include "io/CheckpointFile.hpp"
#include "run/TimeSeries.hpp"
#include "TestSupport.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

using namespace lbm;
namespace fs = std::filesystem;

namespace
{

const char* threeDisks =
    "x,y,d\n0.001,0.0007,0.0008\n0.002,0.0013,0.0008\n0.003,0.0006,0.0008\n";

//- A 40 x 20 periodic case over the particle file p.csv of d (not
//  written when particles is empty: no particles), for steps steps into
//  d/out, restarted from restart if not empty; edit changes the JSON
nlohmann::json caseJson(const fs::path& d, const std::string& particles,
                        long steps, const std::string& out,
                        const std::string& restart)
{
    nlohmann::json j = {
        {"domain", {{"lengthX", 0.004}, {"lengthY", 0.002},
                    {"spacing", 1e-4}, {"boundaryX", "periodic"}}},
        {"fluid", {{"density", 1000}, {"kinematicViscosity", 1e-6}}},
        {"flow", {{"hydraulicGradient", 0.001}}},
        {"run", {{"maxSteps", steps}, {"checkInterval", 25},
                 {"steadyTolerance", 1e-15}, {"progressInterval", 0}}},
        {"output", {{"directory", out}, {"hdf5", false}}}};
    if (!particles.empty())
    {
        std::ofstream(d / "p.csv") << particles;
        j["particles"] = {{"file", "p.csv"}};
    }
    if (!restart.empty()) { j["run"]["restartFrom"] = restart; }
    return j;
}

void runJson(const fs::path& d, const nlohmann::json& j)
{
    std::ostringstream log;
    runCase(parseCase(j.dump(), d.string()), log);
}

//- Every file of a directory and its bytes
std::map<std::string, std::string> snapshot(const fs::path& dir)
{
    std::map<std::string, std::string> m;
    for (const auto& e : fs::directory_iterator(dir))
    {
        m[e.path().filename().string()] = lbmTest::fileBytes(e.path());
    }
    return m;
}

//- The CaseError of running j (empty if it runs), checking that the
//  output directory d/out is left as it was
std::string refusal(const fs::path& d, const nlohmann::json& j)
{
    const auto before = snapshot(d / "out");
    std::string msg;
    try
    {
        runJson(d, j);
    }
    catch (const CaseError& e)
    {
        msg = e.what();
    }
    const auto after = snapshot(d / "out");
    std::string touched;
    for (const auto& [name, bytes] : after)
    {
        const auto b = before.find(name);
        if (b == before.end() || b->second != bytes) { touched += " " + name; }
    }
    EXPECT_EQ(after.size(), before.size()) << "files added or removed";
    EXPECT_EQ(touched, "") << "outputs touched; message: " << msg;
    return msg;
}

} // namespace

TEST(RestartCase, checkpointOfOtherParticlesIsRefusedBeforeAnyOutput)
{
    const lbmTest::TempDir tmp("restartOtherDisks");
    const fs::path d = tmp.path();
    runJson(d, caseJson(d, threeDisks, 100, "out", ""));
    const std::string ck = (d / "out" / "checkpoint.bin").string();
    // Lattice units as the case computes them (x / h, d / 2h)
    const double h = 1e-4;
    const std::map<std::string, std::string> variants = {
        {"x,y,d\n0.001,0.0007,0.0008\n0.002,0.0013,0.0008\n",
         "disk count: checkpoint 3, case 2"},
        {std::string(threeDisks) + "0.0035,0.0015,0.0004\n",
         "disk count: checkpoint 3, case 4"},
        {"x,y,d\n0.001,0.0007,0.0008\n0.0021,0.0013,0.0008\n"
         "0.003,0.0006,0.0008\n", "disk 2 x (lattice units): checkpoint "
         + roundTrip(0.002 / h) + ", case " + roundTrip(0.0021 / h)},
        {"x,y,d\n0.001,0.0007,0.0008\n0.002,0.0013,0.001\n"
         "0.003,0.0006,0.0008\n", "disk 2 radius (lattice units): "
         "checkpoint " + roundTrip(0.5 * 0.0008 / h) + ", case "
         + roundTrip(0.5 * 0.001 / h)},
        {"x,y,d,u\n0.001,0.0007,0.0008,0\n0.002,0.0013,0.0008,0\n"
         "0.003,0.0006,0.0008,1e-4\n", "disk 3 velocity x (lattice units): "
         "checkpoint 0, case "}};
    for (const auto& [particles, expected] : variants)
    {
        SCOPED_TRACE(expected);
        const std::string m = refusal(d, caseJson(d, particles, 200, "out",
                                                  "out/checkpoint.bin"));
        EXPECT_NE(m.find("run.restartFrom: checkpoint " + ck
                         + " belongs to another case"), std::string::npos)
            << m;
        EXPECT_NE(m.find("run.restartFrom: " + expected), std::string::npos)
            << m;
    }
}

TEST(RestartCase, zeroDiskCheckpointIntoThreeDiskCaseIsRefused)
{
    // It crashed (segmentation fault) in runCase
    const lbmTest::TempDir tmp("restartZeroDisks");
    const fs::path d = tmp.path();
    runJson(d, caseJson(d, "", 50, "out", ""));
    const std::string m = refusal(d, caseJson(d, threeDisks, 100, "out",
                                              "out/checkpoint.bin"));
    EXPECT_NE(m.find("disk count: checkpoint 0, case 3"), std::string::npos)
        << m;
}

TEST(RestartCase, checkpointOfOtherCaseParametersIsRefused)
{
    const lbmTest::TempDir tmp("restartOtherCase");
    const fs::path d = tmp.path();
    nlohmann::json j = caseJson(d, threeDisks, 100, "out", "");
    j["lattice"] = {{"tau", 0.7}};
    runJson(d, j);
    j["run"]["maxSteps"] = 200;
    j["run"]["restartFrom"] = "out/checkpoint.bin";
    auto refusedWith = [&](const std::string& pointer,
                           const nlohmann::json& value)
    {
        nlohmann::json k = j;
        k[nlohmann::json::json_pointer(pointer)] = value;
        return refusal(d, k);
    };
    // tau given: a viscosity changes dt only, not the lattice
    std::string m = refusedWith("/fluid/kinematicViscosity", 2e-6);
    EXPECT_NE(m.find("fluid.kinematicViscosity: checkpoint 1e-06, case "
                     "2e-06"), std::string::npos) << m;
    EXPECT_NE(m.find("time step dt: checkpoint"), std::string::npos) << m;
    m = refusedWith("/lattice/tau", 0.8);
    EXPECT_NE(m.find("tau: checkpoint 0.7, case 0.8"), std::string::npos)
        << m;
    m = refusedWith("/lattice/collision", "BGK");
    EXPECT_NE(m.find("collision: checkpoint TRT, case BGK"),
              std::string::npos) << m;
    m = refusedWith("/flow/hydraulicGradient", 0.002);
    EXPECT_NE(m.find("body force x (lattice): checkpoint"), std::string::npos)
        << m;
    m = refusedWith("/flow/bodyForceOn", "fluid");
    EXPECT_NE(m.find("body force on: checkpoint mixture, case fluid"),
              std::string::npos) << m;
    m = refusedWith("/particles/hydrodynamicFactor", 0.9);
    EXPECT_NE(m.find("particles.hydrodynamicFactor: checkpoint 1, case 0.9"),
              std::string::npos) << m;
    // What may change: the kernel, the run's and the output's keys
    nlohmann::json k = j;
    k["lattice"]["kernel"] = "pull";
    k["run"]["checkpointInterval"] = 50;
    EXPECT_NO_THROW(runJson(d, k));
}

TEST(RestartCase, corruptCheckpointIsRefusedBeforeAnyOutput)
{
    const lbmTest::TempDir tmp("restartCorrupt");
    const fs::path d = tmp.path();
    runJson(d, caseJson(d, threeDisks, 100, "out", ""));
    const std::string good = lbmTest::fileBytes(d / "out" / "checkpoint.bin");
    const std::string ck = (d / "ck.bin").string();
    const nlohmann::json j = caseJson(d, threeDisks, 200, "out", "ck.bin");
    std::string b = good;
    b[good.size() * 2 / 3] ^= 0x01;  // a population
    std::ofstream(ck, std::ios::binary) << b;
    std::string m = refusal(d, j);
    EXPECT_NE(m.find("run.restartFrom: checkpoint " + ck
                     + ": checksum mismatch"), std::string::npos) << m;
    std::ofstream(ck, std::ios::binary | std::ios::trunc)
        << good.substr(0, 1000);
    m = refusal(d, j);
    EXPECT_NE(m.find("checkpoint " + ck + " is truncated at byte 1000 of "
                     + std::to_string(good.size())), std::string::npos) << m;
}

TEST(RestartCase, timeSeriesOfAKilledRunIsTrimmedToTheCheckpoint)
{
    // Uninterrupted 300 steps against 200 steps whose series then got
    // what a run killed after its checkpoint leaves: later rows, a
    // malformed line, a partial last row; restarted to 300
    const lbmTest::TempDir tmp("restartSeries");
    const fs::path d = tmp.path();
    runJson(d, caseJson(d, threeDisks, 300, "full", ""));
    nlohmann::json j = caseJson(d, threeDisks, 200, "out", "");
    runJson(d, j);
    const std::string ts = (d / "out" / "timeSeries.csv").string();
    const std::string at200 = lbmTest::fileBytes(ts);
    std::ofstream(ts, std::ios::app)
        << "225,1,2,3,4,5,6\n" << "2\n" << "#garbage\n" << "250,0.00";
    j = caseJson(d, threeDisks, 300, "out", "out/checkpoint.bin");
    runJson(d, j);
    EXPECT_EQ(lbmTest::fileBytes(ts),
              lbmTest::fileBytes(d / "full" / "timeSeries.csv"));
    // The trim alone, and the rows it keeps
    std::ofstream(ts, std::ios::trunc) << at200 << "2\n225,1,2,3,4,5,6\n1";
    const run::SeriesTrim t = run::trimTimeSeries(ts, 200);
    EXPECT_EQ(lbmTest::fileBytes(ts), at200);
    EXPECT_EQ(t.keptRows, 8);  // steps 25 .. 200
    EXPECT_EQ(t.lastStep, 200);
    EXPECT_EQ(t.droppedLines, 2);
    EXPECT_TRUE(t.partialLine);
}

TEST(RestartCase, syncedSeriesIsOnDiskWhileOpen)
{
    const lbmTest::TempDir tmp("seriesSync");
    std::ostringstream log;
    run::TimeSeries ts(tmp.path().string(), false, 0, log);
    for (long s = 1; s <= 3; ++s) { ts.row(s, 0.5 * s, 1, 2, 3, 4, 5); }
    ts.sync();
    const std::string text = lbmTest::fileBytes(tmp.path() / "timeSeries.csv");
    EXPECT_EQ(text.substr(text.find('\n') + 1),
              "1,0.5,1,2,3,4,5\n2,1,1,2,3,4,5\n3,1.5,1,2,3,4,5\n");
}

#ifdef LBMIMB2D_BIN
TEST(RestartCase, killedRunKeepsTheSeriesOfItsLastCheckpoint)
{
    // lbmImb2D killed with SIGKILL after a few checkpoints: the series
    // on disk has the row of the checkpoint's step (the rows are synced
    // before each checkpoint is written), and a restart continues it
    const lbmTest::TempDir tmp("killed");
    const fs::path d = tmp.path();
    nlohmann::json j = caseJson(d, threeDisks, 100000000, "out", "");
    j["run"]["checkInterval"] = 5;
    j["run"]["checkpointInterval"] = 20;
    std::ofstream(d / "case.json") << j.dump();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        const std::string out = (d / "log.txt").string();
        std::freopen(out.c_str(), "w", stdout);
        execl(LBMIMB2D_BIN, LBMIMB2D_BIN, (d / "case.json").c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    const fs::path ck = d / "out" / "checkpoint.bin";
    long step = 0;
    for (int k = 0; k < 600 && step < 200; ++k)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        try { step = readCheckpointInfo(ck.string()).step; }
        catch (const CheckpointError&) {}
    }
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_GE(step, 200) << "no checkpoint in 30 s";
    step = readCheckpointInfo(ck.string()).step;
    const std::string series = lbmTest::fileBytes(d / "out" / "timeSeries.csv");
    EXPECT_NE(series.find("\n" + std::to_string(step) + ","),
              std::string::npos) << "no row of checkpoint step " << step;
    j["run"]["maxSteps"] = step + 20;
    j["run"]["restartFrom"] = "out/checkpoint.bin";
    runJson(d, j);
    const std::string after = lbmTest::fileBytes(d / "out" / "timeSeries.csv");
    EXPECT_EQ(after.substr(0, after.find("\n" + std::to_string(step) + ",")),
              series.substr(0, series.find("\n" + std::to_string(step) + ",")));
    EXPECT_EQ(after.back(), '\n');
    EXPECT_NE(after.find("\n" + std::to_string(step + 20) + ","),
              std::string::npos);
}
#endif
