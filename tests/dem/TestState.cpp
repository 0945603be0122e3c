/*---------------------------------------------------------------------------*\
    TestState.cpp -- restart = uninterrupted: a frictional, rolling-resistant
    bed between a fixed and a moving wall, periodic in x, with a
    velocity-dependent external force (the coupling's drag hook), run 400
    steps in one go, and 200 steps + writeState/readState into a fresh
    set-up + restore + 200 steps, ends bitwise equal (positions, velocities,
    spins, forces, contact history through the forces, neighbour builds,
    time).  A state that does not fit the set-up, or a damaged state folder,
    is an InputError naming what is wrong.
\*---------------------------------------------------------------------------*/

#include "TestHelpers.hpp"
#include "io/StateFile.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

using namespace dem;
using namespace demtest;

namespace
{

//- The set-up (no steps): 300 disks falling onto a wall while the top
//  wall moves down
void makeBed(Simulation& sim, int count = 300)
{
    Rng rng(7);
    const double L = 0.04;
    sim.domain.lo = Vec2(0.0, 0.0);
    sim.domain.hi = Vec2(L, L);
    sim.domain.periodicX = true;
    sim.gravity = Vec2(0.0, -9.81);
    for (int i = 0; i < count; ++i)
    {
        const Vec2 x(rng(0.0, L), rng(0.001, 0.039));
        const Vec2 v(rng(-0.2, 0.2), rng(-0.2, 0.2));
        sim.particles.add(x, rng(1.0e-3, 1.6e-3), 2500.0, 0, v, rng(-5, 5));
    }
    ContactLaw law = linearLaw(1e-4, 0.5, diskMass(1e-3, 2500.0), 0.4);
    law.rollingFriction = 0.05;
    sim.materials.set(0, law);
    sim.walls.push_back(Wall::halfPlane(Vec2(0.0, 0.0), Vec2(0.0, 1.0)));
    Wall top = Wall::halfPlane(Vec2(0.0, L), Vec2(0.0, -1.0));
    top.velocity = Vec2(0.0, -0.05);
    sim.walls.push_back(top);
    sim.dt = 1e-4/50.0;
    sim.forceHook = [](Simulation& s)
    {
        for (std::size_t i = 0; i < s.particles.size(); ++i)
        {
            s.particles.fExt[i] = -1e-3*s.particles.v[i];
        }
    };
}

void expectBitwiseEqual(const Simulation& a, const Simulation& b)
{
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i)
    {
        ASSERT_EQ(a.particles.x[i], b.particles.x[i]) << "particle " << i;
        ASSERT_EQ(a.particles.v[i], b.particles.v[i]) << "particle " << i;
        ASSERT_EQ(a.particles.omega[i], b.particles.omega[i]);
        ASSERT_EQ(a.particles.theta[i], b.particles.theta[i]);
        ASSERT_EQ(a.particles.f[i], b.particles.f[i]);
        ASSERT_EQ(a.particles.torque[i], b.particles.torque[i]);
    }
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.steps(), b.steps());
    EXPECT_EQ(a.neighbours().builds(), b.neighbours().builds());
    EXPECT_EQ(a.elasticEnergy(), b.elasticEnergy());
    EXPECT_EQ(a.wallForce(1), b.wallForce(1));
    EXPECT_EQ(a.walls[1].a, b.walls[1].a);
}

} // namespace


TEST(state, restartFromWrittenStateContinuesBitwise)
{
    Simulation whole;
    makeBed(whole);
    whole.setup();
    for (int s = 0; s < 400; ++s) whole.step();
    ASSERT_GT(whole.contactCount(), 20);

    Simulation first;
    makeBed(first);
    first.setup();
    for (int s = 0; s < 200; ++s) first.step();
    const long buildsAtHalf = first.neighbours().builds();
    testSupport::TempDir dir("demState");
    writeState((dir.path()/"state").string(), first.state(), {{"extra", 0.25}});

    std::map<std::string, double> extras;
    const SimulationState s = readState((dir.path()/"state").string(), &extras);
    EXPECT_EQ(extras.at("extra"), 0.25);
    Simulation second;
    makeBed(second);
    second.setup();
    second.restore(s);
    for (int k = 0; k < 200; ++k) second.step();
    EXPECT_GT(whole.neighbours().builds(), buildsAtHalf);
    expectBitwiseEqual(whole, second);
}


TEST(state, restoreWithoutSetupSetsUpFirst)
{
    Simulation whole;
    makeBed(whole, 100);
    for (int s = 0; s < 100; ++s) whole.step();
    Simulation first;
    makeBed(first, 100);
    for (int s = 0; s < 50; ++s) first.step();
    Simulation second;
    makeBed(second, 100);
    second.restore(first.state());
    for (int s = 0; s < 50; ++s) second.step();
    expectBitwiseEqual(whole, second);
}


TEST(state, stateOfAnotherSetUpIsRefused)
{
    Simulation a;
    makeBed(a, 100);
    a.setup();
    Simulation fewer;
    makeBed(fewer, 99);
    try
    {
        fewer.restore(a.state());
        FAIL() << "restored 100 particles into 99";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("particle count 100 in the state, 99"),
                  std::string::npos) << e.what();
    }
    SimulationState s = a.state();
    s.radius[3] *= 2;
    Simulation b;
    makeBed(b, 100);
    try
    {
        b.restore(s);
        FAIL() << "restored a different radius";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("particle 3 radius"), std::string::npos)
            << e.what();
    }
    s = a.state();
    s.wallA.pop_back();
    EXPECT_THROW(b.restore(s), InputError);
}


TEST(state, damagedStateFolderIsRefusedNamingTheFile)
{
    Simulation a;
    makeBed(a, 100);
    a.setup();
    for (int s = 0; s < 20; ++s) a.step();
    testSupport::TempDir dir("demState");
    const std::string d = (dir.path()/"s").string();
    auto message = [&]() -> std::string
    {
        try
        {
            readState(d);
        }
        catch (const InputError& e)
        {
            return e.what();
        }
        return "";
    };

    writeState(d, a.state());
    std::filesystem::remove(d + "/state.csv");
    EXPECT_NE(message().find("state.csv: no such file"), std::string::npos) << message();

    // a particle row lost (an interrupted write of a hand-edited folder)
    writeState(d, a.state());
    {
        std::ifstream in(d + "/particles.csv");
        std::string all, line;
        std::getline(in, line);
        all = line + "\n";
        std::getline(in, line);   // drop the first particle
        while (std::getline(in, line)) all += line + "\n";
        std::ofstream(d + "/particles.csv") << all;
    }
    EXPECT_NE(message().find("particles.csv: 99 rows, state.csv says 100"),
              std::string::npos) << message();

    // a count no integer holds
    writeState(d, a.state(), {});
    {
        std::ifstream in(d + "/state.csv");
        std::string all, line;
        while (std::getline(in, line))
        {
            all += (line.rfind("steps,", 0) == 0 ? "steps,1e300" : line) + "\n";
        }
        std::ofstream(d + "/state.csv") << all;
    }
    EXPECT_NE(message().find("steps 1e+300 is not a count"), std::string::npos) << message();

    // a damaged number: the second cell of the first pair
    writeState(d, a.state());
    {
        std::ifstream in(d + "/pairs.csv");
        std::string all, line;
        std::getline(in, line);
        all = line + "\n";
        std::getline(in, line);
        all += line.substr(0, line.find(',')) + ",x"
             + line.substr(line.find(',', line.find(',') + 1)) + "\n";
        while (std::getline(in, line)) all += line + "\n";
        std::ofstream(d + "/pairs.csv") << all;
    }
    EXPECT_NE(message().find("pairs.csv:2: column 'j': 'x'"), std::string::npos)
        << message();

    // a radius that is not one
    writeState(d, a.state());
    {
        std::ifstream in(d + "/particles.csv");
        std::string all, line;
        std::getline(in, line);
        all = line + "\n";
        std::getline(in, line);
        // x,y,vx,vy,r,...: the fifth cell
        std::size_t c = 0;
        for (int k = 0; k < 4; ++k) c = line.find(',', c) + 1;
        all += line.substr(0, c) + "0" + line.substr(line.find(',', c)) + "\n";
        while (std::getline(in, line)) all += line + "\n";
        std::ofstream(d + "/particles.csv") << all;
    }
    EXPECT_NE(message().find("particles.csv:2: column 'r': 0 is not a radius"),
              std::string::npos) << message();
}
