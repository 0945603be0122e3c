/*---------------------------------------------------------------------------*\
    TestPacking.cpp -- packing generation (src/dem/packing) and the demPack
    tool: target porosity, overlaps, determinism, unreachable targets, the
    seed paper's Table 1 packings, CSV round trip, CLI exit codes.

    Porosity reference: the seed's convention eps_h = 1 - N pi (0.85 d)^2/4
    / (L H) (validation/seedTable1/README.md), which gives 0.52902, 0.69500,
    0.79572, 0.90070 for 332, 215, 144, 70 disks of 2 mm in 8 x 2 cm.
\*---------------------------------------------------------------------------*/

#include "TestHelpers.hpp"
#include "packing/Packing.hpp"
#include "packing/PackingProgress.hpp"

#include "machineMemory.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

using namespace dem;
using demtest::TempDir;

namespace
{

PackingRequest seedBox()
{
    PackingRequest r;
    r.box.lo = Vec2(0.0, 0.0);
    r.box.hi = Vec2(0.08, 0.02);
    r.box.periodicY = true;
    r.hydroFactor = 0.85;
    return r;
}

// every disk inside the walls (x) to the overlap tolerance
void expectInsideWalls(const Packing& p, double tol)
{
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        EXPECT_GE(p.x[i].x() - 0.5*p.d[i], p.box.lo.x() - tol*p.d[i]);
        EXPECT_LE(p.x[i].x() + 0.5*p.d[i], p.box.hi.x() + tol*p.d[i]);
        EXPECT_GE(p.x[i].y(), p.box.lo.y());
        EXPECT_LT(p.x[i].y(), p.box.hi.y());
    }
}

} // namespace


// The seed's four d = 2 mm packings: exact counts, hydrodynamic porosity =
// the seed's values (5 digits: they are the paper's rounding), largest
// overlap below the requested tolerance 1e-4 d (the overlaps the LBM sees
// are nil: d_h = 0.85 d leaves a 0.15 d gap between touching disks).
TEST(Packing, seedTable1TwoMillimetrePackings)
{
    const int counts[] = {332, 215, 144, 70};
    const double eps[] = {0.52902, 0.69500, 0.79572, 0.90070};
    for (int k = 0; k < 4; ++k)
    {
        PackingRequest r = seedBox();
        r.count = counts[k];
        r.diameter = 2e-3;
        r.seed = 11 + k;
        const Packing p = makePacking(r);
        ASSERT_EQ(static_cast<int>(p.x.size()), counts[k]);
        EXPECT_NEAR(p.hydroPorosity, eps[k], 5e-6) << counts[k];
        EXPECT_LE(p.maxOverlap, r.overlapTolerance) << counts[k];
        // independent overlap check on the output (linked cells)
        EXPECT_LE(maxRelativeOverlap(p.x, p.d, p.box), 1e-4);
        expectInsideWalls(p, 1e-4);
    }
}


// The dense packing is statistically homogeneous (no clusters and voids,
// which a pulling dashpot, an inelastic or a drifting growth gas leave:
// those gave strips of 30..51 disks): counts of centres in eight 1 cm
// strips within 15 % of the mean 41.5 (measured 39..45 over 12 seeds;
// an equilibrium disk fluid at this density fluctuates by ~ +-3), and
// in 2 x 8 cells within 30 %.
TEST(Packing, densePackingIsHomogeneous)
{
    PackingRequest r = seedBox();
    r.count = 332;
    r.diameter = 2e-3;
    r.seed = 5;
    const Packing p = makePacking(r);
    int strips[8] = {0}, cells[8][2] = {{0}};
    for (const Vec2& x : p.x)
    {
        const int sx = std::min(7, static_cast<int>(x.x()/0.01));
        const int sy = std::min(1, static_cast<int>(x.y()/0.01));
        ++strips[sx];
        ++cells[sx][sy];
    }
    for (int k = 0; k < 8; ++k)
    {
        EXPECT_NEAR(strips[k], 41.5, 0.15*41.5) << "strip " << k;
        for (int l = 0; l < 2; ++l)
        {
            EXPECT_NEAR(cells[k][l], 20.75, 0.3*20.75)
                << "cell " << k << "," << l;
        }
    }
}


// Porosity given with a diameter: N = round(...); the result is within
// 0.5 % of the target (one disk is 0.14 % of the area here).  Porosity
// given with a count: the diameter is solved, porosity exact.
TEST(Packing, targetPorosityWithinHalfPercent)
{
    for (double target : {0.53, 0.6, 0.7, 0.8, 0.9})
    {
        PackingRequest r = seedBox();
        r.targetPorosity = target;
        r.diameter = 2e-3;
        const Packing p = makePacking(r);
        EXPECT_NEAR(p.hydroPorosity, target, 0.005*target) << target;
        EXPECT_LE(p.maxOverlap, r.overlapTolerance);
    }
    PackingRequest r = seedBox();
    r.targetPorosity = 0.53;
    r.count = 300;
    const Packing p = makePacking(r);
    EXPECT_NEAR(p.hydroPorosity, 0.53, 1e-12);
    EXPECT_EQ(p.x.size(), 300u);
}


// Polydisperse (+-20 %) in a box periodic in both directions.
TEST(Packing, polydispersePeriodicBox)
{
    PackingRequest r;
    r.box.lo = Vec2(0.0, 0.0);
    r.box.hi = Vec2(0.03, 0.03);
    r.box.periodicX = r.box.periodicY = true;
    r.count = 250;
    r.targetPorosity = 0.25;     // real solid fraction 0.75
    r.diameterSpread = 0.2;
    const Packing p = makePacking(r);
    // diameters are rescaled to the target's solid area: within 0.5 %
    // (issue 4), the overlap tolerance being the only slack
    EXPECT_NEAR(p.porosity, 0.25, 0.005*0.25);
    EXPECT_LE(p.maxOverlap, r.overlapTolerance);
}


TEST(Packing, sameSeedIdenticalOtherSeedDifferent)
{
    PackingRequest r = seedBox();
    r.count = 215;
    r.diameter = 2e-3;
    r.seed = 42;
    const Packing a = makePacking(r);
    const Packing b = makePacking(r);
    ASSERT_EQ(a.x.size(), b.x.size());
    bool identical = true;
    for (std::size_t i = 0; i < a.x.size(); ++i)
    {
        identical = identical && a.x[i] == b.x[i] && a.d[i] == b.d[i];
    }
    EXPECT_TRUE(identical);
    r.seed = 43;
    const Packing c = makePacking(r);
    EXPECT_NE(a.x[0], c.x[0]);
    // and the files are byte-identical
    const TempDir tmp;
    writeCsv(tmp/"packA.csv", a);
    writeCsv(tmp/"packB.csv", b);
    std::ifstream fa(tmp/"packA.csv"), fb(tmp/"packB.csv");
    std::stringstream sa, sb;
    sa << fa.rdbuf();
    sb << fb.rdbuf();
    EXPECT_EQ(sa.str(), sb.str());
}


TEST(Packing, unreachableTargetsAreReported)
{
    // above the hexagonal limit: refused at once, with the reason
    PackingRequest r = seedBox();
    r.count = 480;
    r.diameter = 2e-3;
    try
    {
        makePacking(r);
        FAIL() << "expected UnreachableTarget";
    }
    catch (const UnreachableTarget& e)
    {
        EXPECT_NE(std::string(e.what()).find("densest disk packing"),
            std::string::npos) << e.what();
    }
    // below the hexagonal limit but beyond random jamming (polydisperse
    // +-30 %, so no crystal can form; a monodisperse set in a small
    // periodic box may crystallise and succeed): jams
    PackingRequest j;
    j.box.lo = Vec2(0.0, 0.0);
    j.box.hi = Vec2(0.03, 0.03);
    j.box.periodicX = j.box.periodicY = true;
    j.targetPorosity = 0.12;     // solid fraction 0.88
    j.diameter = 2e-3;
    j.diameterSpread = 0.3;
    j.maxRelaxSteps = 20000;
    try
    {
        makePacking(j);
        FAIL() << "expected UnreachableTarget";
    }
    catch (const UnreachableTarget& e)
    {
        EXPECT_NE(std::string(e.what()).find("jammed"), std::string::npos)
            << e.what();
    }
    // bad requests
    PackingRequest b = seedBox();
    b.count = 10;
    EXPECT_THROW(makePacking(b), InputError);          // only one given
    b.diameter = 2e-3;
    b.hydroFactor = 1.5;
    EXPECT_THROW(makePacking(b), InputError);
}


// Gravity deposition: at rest in the box, no overlap beyond the tolerance,
// deterministic.  Porosity of the bed (bottom to top disk) is that of a
// random frictional deposit: loose, between 0.15 and 0.30 (real d) for
// monodisperse disks with mu = 0.5 (random close packing 0.16).
TEST(Packing, gravityDepositionSettlesInBox)
{
    PackingRequest r;
    r.method = PackingRequest::Method::deposition;
    r.box.lo = Vec2(0.0, 0.0);
    r.box.hi = Vec2(0.02, 0.04);
    r.count = 60;
    r.diameter = 2e-3;
    r.diameterSpread = 0.1;
    r.overlapTolerance = 1e-3;
    const Packing a = makePacking(r);
    ASSERT_EQ(a.x.size(), 60u);
    EXPECT_LE(a.maxOverlap, 1e-3);
    EXPECT_GT(a.porosity, 0.10);
    EXPECT_LT(a.porosity, 0.35);
    for (std::size_t i = 0; i < a.x.size(); ++i)
    {
        EXPECT_GE(a.x[i].y() - 0.5*a.d[i], -1e-3*a.d[i]);
    }
    const Packing b = makePacking(r);
    EXPECT_EQ(a.x, b.x);
}


TEST(Packing, csvRoundTripAndBadCsv)
{
    PackingRequest r = seedBox();
    r.count = 70;
    r.diameter = 2e-3;
    const Packing p = makePacking(r);
    const TempDir tmp;
    writeCsv(tmp/"roundTrip.csv", p);
    std::vector<Vec2> x;
    std::vector<double> d;
    readCsv(tmp/"roundTrip.csv", x, d);
    EXPECT_EQ(x, p.x);     // 17 significant digits: exact round trip
    EXPECT_EQ(d, p.d);
    {
        std::ofstream os(tmp/"bad.csv");
        os << "x,y\n1,2\n";
    }
    EXPECT_THROW(readCsv(tmp/"bad.csv", x, d), InputError);
    {
        std::ofstream os(tmp/"bad.csv");
        os << "x,y,d\n1,2,abc\n";
    }
    try
    {
        readCsv(tmp/"bad.csv", x, d);
        FAIL();
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos);
    }
}


#ifdef DEMPACK_EXE
// The CLI: exit 0 and a CSV; exit 2 and "unreachable" for an impossible
// target; exit 1 for an incomplete request.
TEST(DemPack, exitCodesAndMessages)
{
    const std::string exe = DEMPACK_EXE;
    const TempDir tmp;
    const std::string out = tmp/"pack.csv";
    auto run = [&](const std::string& args)
    {
        const std::string cmd = exe + " " + args + " > " + (tmp/"log.txt")
            + " 2>&1";
        const int st = std::system(cmd.c_str());
        std::ifstream is(tmp/"log.txt");
        std::stringstream ss;
        ss << is.rdbuf();
        return std::make_pair(WEXITSTATUS(st), ss.str());
    };
    auto ok = run("-n 144 -d 2e-3 -f 0.85 -o " + out);
    EXPECT_EQ(ok.first, 0) << ok.second;
    EXPECT_NE(ok.second.find("0.79572"), std::string::npos) << ok.second;
    std::vector<Vec2> x;
    std::vector<double> d;
    readCsv(out, x, d);
    EXPECT_EQ(x.size(), 144u);
    auto bad = run("-n 480 -d 2e-3 -o " + out);
    EXPECT_EQ(bad.first, 2);
    EXPECT_NE(bad.second.find("unreachable"), std::string::npos) << bad.second;
    auto incomplete = run("-n 10 -o " + out);
    EXPECT_EQ(incomplete.first, 1);
    EXPECT_NE(incomplete.second.find("two of count, diameter and porosity"),
        std::string::npos) << incomplete.second;
}
#endif


#ifdef DEMPACK_EXE
// Command-line errors exit 1 (the documented "invalid input"), not CLI11's
// own codes (105, 109), and a range error states the bound as written
TEST(DemPack, commandLineErrorsExit1)
{
    const TempDir tmp;
    const std::string out = tmp/"pack.csv";
    auto run = [&](const std::string& args)
    {
        const std::string cmd = std::string(DEMPACK_EXE) + " " + args + " > "
            + (tmp/"log.txt") + " 2>&1";
        const int st = std::system(cmd.c_str());
        std::ifstream is(tmp/"log.txt");
        std::stringstream ss;
        ss << is.rdbuf();
        return std::make_pair(WEXITSTATUS(st), ss.str());
    };
    const auto negative = run("-n -5 -d 2e-3 -o " + out);
    EXPECT_EQ(negative.first, 1) << negative.second;
    EXPECT_NE(negative.second.find("--count: '-5' must be a finite number > 0"),
              std::string::npos) << negative.second;
    EXPECT_LT(negative.second.size(), 200u) << negative.second;
    const auto text = run("-n 5 -d abc -o " + out);
    EXPECT_EQ(text.first, 1) << text.second;
    EXPECT_NE(text.second.find("--diameter"), std::string::npos) << text.second;
    const auto gap = run("-n 10 -d 2e-3 --end-gap 0.05 -o " + out);
    EXPECT_EQ(gap.first, 1) << gap.second;
    EXPECT_NE(gap.second.find("--end-gap 0.05 m leaves no room"),
              std::string::npos) << gap.second;
    EXPECT_EQ(run("--no-such-option").first, 1);
    EXPECT_EQ(run("--help").first, 0);
    EXPECT_FALSE(std::ifstream(out).good());
}
#endif


#ifdef DEMPACK_EXE
// --seed-table1 leaves a 0.3 mm gap at both x ends, so that the LBM's
// pressure inlet/outlet (which wants >= 2 cells of 0.1 mm of fluid before a
// hydrodynamic disk) accepts the packings, and still reports the seed's
// porosity over the whole 8 x 2 cm box (validation/seedTable1/README.md: 0.52902)
TEST(DemPack, seedTable1PackingsKeepClearOfTheEnds)
{
    const TempDir tmp;
    const std::string dir = tmp/"table1";
    const std::string cmd = std::string(DEMPACK_EXE) + " --seed-table1 " + dir
        + " > " + (tmp/"log.txt") + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream log(tmp/"log.txt");
    std::stringstream ss;
    ss << log.rdbuf();
    EXPECT_NE(ss.str().find("N =  332  d = 0.002 m  porosity = 0.34812  hydrodynamic"
                            " porosity (d_h = 0.85 d) = 0.52902"), std::string::npos)
        << ss.str();
    std::vector<Vec2> x;
    std::vector<double> d;
    readCsv(dir + "/table1_d2mm_N332.csv", x, d);
    ASSERT_EQ(x.size(), 332u);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        // the whole disk (not only d_h) inside [0.3 mm, L - 0.3 mm], up to
        // the overlap tolerance with the walls (1e-4 d)
        EXPECT_GE(x[i].x() - 0.5*d[i], 3e-4 - 1e-4*d[i]) << i;
        EXPECT_LE(x[i].x() + 0.5*d[i], 0.08 - 3e-4 + 1e-4*d[i]) << i;
    }
}
#endif


namespace
{

// demPack's default box (8 x 2 cm, periodic in y, walls in x)
PackingRequest defaultBoxDeposition()
{
    PackingRequest r;
    r.method = PackingRequest::Method::deposition;
    r.box.lo = Vec2(0.0, 0.0);
    r.box.hi = Vec2(0.08, 0.02);
    r.box.periodicY = true;
    r.count = 50;
    r.diameter = 2e-3;
    return r;
}

// The message of the error E makePacking(r) throws ("" if none)
template<class E>
std::string packingError(const PackingRequest& r)
{
    try
    {
        makePacking(r);
    }
    catch (const E& e)
    {
        return e.what();
    }
    return std::string();
}

} // namespace


// The defaults of a deposition (demPack --method deposition -n 50 -d 2e-3)
// come to rest: fewer disks than fill a row leave gaps, and over a gap an
// arch of three disks creeps open (the lower disks roll on the floor) until
// rolling friction holds it; the deposit is within the overlap tolerance
// (checked again independently) and on the floor
TEST(Packing, defaultDepositionComesToRest)
{
    const PackingRequest r = defaultBoxDeposition();
    const Packing p = makePacking(r);
    ASSERT_EQ(p.x.size(), 50u);
    EXPECT_EQ(p.method, "deposition");
    EXPECT_LE(p.maxOverlap, r.overlapTolerance);
    EXPECT_LE(maxRelativeOverlap(p.x, p.d, p.box), r.overlapTolerance);
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        EXPECT_GE(p.x[i].y() - 0.5*p.d[i], -r.overlapTolerance*p.d[i]) << i;
        EXPECT_GE(p.x[i].x() - 0.5*p.d[i], -r.overlapTolerance*p.d[i]) << i;
        EXPECT_LE(p.x[i].x() + 0.5*p.d[i], 0.08 + r.overlapTolerance*p.d[i])
            << i;
    }
    // two rows' worth of disks over 40 places: a loose bed below 3 d
    EXPECT_LT(p.box.hi.y(), 3.0*r.diameter);
    EXPECT_GT(p.porosity, 0.2);
    EXPECT_LT(p.porosity, 0.7);
}


// Without rolling friction that arch never stops (the damping only slows
// its creep): the settling stops at its simulated-time limit with what did
// not converge, the measure reached against the target and what to change
TEST(Packing, depositionSettlingStopsAtItsTimeLimit)
{
    PackingRequest r = defaultBoxDeposition();
    r.rollingFriction = 0.0;
    r.maxSettleFallTimes = 5.0;
    const std::string m = packingError<UnreachableTarget>(r);
    EXPECT_NE(m.find("the deposition did not come to rest within 5 fall"
                     " times"), std::string::npos) << m;
    EXPECT_NE(m.find("still moves at"), std::string::npos) << m;
    EXPECT_NE(m.find("at rest is below"), std::string::npos) << m;
    EXPECT_NE(m.find("more rolling friction"), std::string::npos) << m;
}


// A wide spread of diameters comes to rest too (the smallest disks set the
// time step, so it takes longer, not for ever), within the tolerance
TEST(Packing, polydisperseDepositionComesToRest)
{
    PackingRequest r = defaultBoxDeposition();
    r.box.hi = Vec2(0.02, 0.02);
    r.box.periodicY = false;
    r.count = 30;
    r.diameterSpread = 0.6;
    const Packing p = makePacking(r);
    ASSERT_EQ(p.x.size(), 30u);
    EXPECT_LE(maxRelativeOverlap(p.x, p.d, p.box), r.overlapTolerance);
}


// Long stages write progress lines (stage, step of the stage's length or
// limit, the convergence measure, the time left); writing them does not
// change the packing
TEST(Packing, progressLinesNameStageStepMeasureAndTimeLeft)
{
    std::vector<std::string> lines;
    auto collect = [&](const std::string& s) { lines.push_back(s); };
    auto count = [&](const std::string& a, const std::string& b)
    {
        int n = 0;
        for (const std::string& l : lines)
        {
            n += l.find(a) != std::string::npos
              && l.find(b) != std::string::npos
              && l.find(" left") != std::string::npos;
        }
        return n;
    };
    PackingRequest c = seedBox();
    c.count = 144;
    c.diameter = 2e-3;
    const Packing quiet = makePacking(c);
    c.progress = collect;
    c.progressInterval = 0.0;
    const Packing told = makePacking(c);
    EXPECT_EQ(quiet.x, told.x);
    EXPECT_GT(count("compaction growth: step ", "radii at "), 0);
    EXPECT_GT(count("compaction relaxation: step ", "largest overlap "), 0);
    EXPECT_GT(count("of at most 400000, largest overlap", "(target 0.0002 d)"),
              0);
    lines.clear();
    PackingRequest d = defaultBoxDeposition();
    d.progress = collect;
    d.progressInterval = 0.0;
    makePacking(d);
    EXPECT_GT(count("deposition settling: step ", "fastest disk "), 0);
    EXPECT_GT(count(" m/s (at rest below ", "at most"), 0);
    EXPECT_EQ(PackingProgress::duration(42.4), "42 s");
    EXPECT_EQ(PackingProgress::duration(1000.0), "17 min");
    EXPECT_EQ(PackingProgress::duration(18720.0), "5.2 h");
}


// Counts beyond int and requests beyond the machine's memory are refused
// before anything is allocated; so is a box too small for the disks
TEST(Packing, oversizedRequestsAreRefused)
{
    PackingRequest r = seedBox();
    r.targetPorosity = 0.5;
    r.diameter = 1e-9;
    // (1 - 0.5) 0.08 0.02 / (pi (0.85e-9)^2/4) disks
    const std::string overflow = packingError<InputError>(r);
    EXPECT_NE(overflow.find("porosity 0.5 with diameter 1e-09 m needs"
        " 1.40982e+15 disks in this box, more than the 2147483647"),
        std::string::npos) << overflow;
    PackingRequest box = seedBox();
    box.box.hi = Vec2(0.08, 0.015);
    box.count = 2;
    box.diameter = 0.01;
    const std::string small = packingError<InputError>(box);
    EXPECT_NE(small.find("box 0.08 x 0.015 m too small for disks of diameter"
        " up to 0.01 m"), std::string::npos) << small;
    PackingRequest limits = defaultBoxDeposition();
    limits.maxSettleFallTimes = 0.0;
    EXPECT_NE(packingError<InputError>(limits).find("maxSettleFallTimes must"
        " be > 0"), std::string::npos);
    limits = defaultBoxDeposition();
    limits.rollingFriction = -0.1;
    EXPECT_NE(packingError<InputError>(limits).find("rollingFriction must be"
        " >= 0"), std::string::npos);
    // 100 disks fit any machine; 1e9 need more than 800 bytes a disk (the
    // particle state alone is ~150)
    PackingRequest few = seedBox();
    few.count = 100;
    few.diameter = 2e-3;
    EXPECT_TRUE(memoryShortfall(resolveRequest(few)).empty());
    PackingRequest big = seedBox();
    big.count = 1000000000;
    big.targetPorosity = 0.5;
    const PackingRequest resolved = resolveRequest(big);
    EXPECT_GT(packingBytesPerDisk(resolved), 800.0);
    EXPECT_LT(packingBytesPerDisk(resolved), 2000.0);
    if (packingBytes(resolved) < io::physicalMemoryBytes())
    {
        GTEST_SKIP() << "this machine has the memory for 1e9 disks";
    }
    const std::string m = memoryShortfall(resolved);
    EXPECT_NE(m.find("needs about "), std::string::npos) << m;
    EXPECT_NE(m.find(" GiB (1000000000 disks of about "), std::string::npos)
        << m;
    EXPECT_NE(m.find("more than this machine's "), std::string::npos) << m;
}


#ifdef DEMPACK_EXE
#if defined(__SANITIZE_ADDRESS__)
#define DEMPACK_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DEMPACK_TEST_ASAN 1
#endif
#endif
#ifndef DEMPACK_TEST_ASAN
#define DEMPACK_TEST_ASAN 0
#endif

namespace
{

// ASan reserves terabytes of address space for its shadow memory: no
// address-space cap in that build (the time limit stays)
const char* const addressCap = DEMPACK_TEST_ASAN ? "" : "ulimit -v 2000000; ";

// exit status and stdout + stderr of demPack with args, run with at most
// 2 GB of address space (addressCap) and 120 s (a request that allocates or runs away
// fails instead of taking the machine)
std::pair<int, std::string> runDemPack
(
    const TempDir& tmp, const std::string& args, const std::string& env = ""
)
{
    const std::string cmd = std::string(addressCap) + env + " timeout 120 "
        + std::string(DEMPACK_EXE) + " " + args + " > " + (tmp/"log.txt")
        + " 2>&1";
    const int st = std::system(cmd.c_str());
    std::ifstream is(tmp/"log.txt");
    std::stringstream ss;
    ss << is.rdbuf();
    return {WEXITSTATUS(st), ss.str()};
}

} // namespace


// -n 1e9 (with a porosity, so the disks are small enough to fit the box)
// is refused at once naming the option, its value, the GiB it needs and
// the machine's; a porosity and diameter that give more disks than int
// likewise; nothing is written
TEST(DemPack, requestBeyondMemoryRefusedBeforeAllocating)
{
    const TempDir tmp;
    const std::string out = tmp/"pack.csv";
    PackingRequest big = seedBox();
    big.count = 1000000000;
    big.targetPorosity = 0.5;
    big.hydroFactor = 1.0;
    big.box.periodicY = true;
    if (packingBytes(resolveRequest(big)) < io::physicalMemoryBytes())
    {
        GTEST_SKIP() << "this machine has the memory for 1e9 disks";
    }
    const auto n = runDemPack(tmp, "-n 1000000000 -p 0.5 -o " + out);
    EXPECT_EQ(n.first, 1) << n.second;
    EXPECT_NE(n.second.find("demPack: --count 1000000000 needs about "),
              std::string::npos) << n.second;
    EXPECT_NE(n.second.find(" GiB (1000000000 disks of about "),
              std::string::npos) << n.second;
    EXPECT_NE(n.second.find("more than this machine's "), std::string::npos)
        << n.second;
    const auto pd = runDemPack(tmp, "-p 0.5 -d 1e-6 -o " + out);
    EXPECT_EQ(pd.first, 1) << pd.second;
    EXPECT_NE(pd.second.find("--porosity 0.5 with --diameter 1e-06 m ("
              "1018591636 disks) needs about "), std::string::npos)
        << pd.second;
    const auto overflow = runDemPack(tmp, "-p 0.5 -d 1e-9 -o " + out);
    EXPECT_EQ(overflow.first, 1) << overflow.second;
    EXPECT_NE(overflow.second.find("more than the 2147483647 a packing can"
              " hold"), std::string::npos) << overflow.second;
    EXPECT_FALSE(std::ifstream(out).good());
}


// Progress lines on stderr (here at every check), none with --quiet
TEST(DemPack, progressLinesUnlessQuiet)
{
    const TempDir tmp;
    const std::string args = "--method deposition -n 50 -d 2e-3"
        " --progress-interval 0 -o " + (tmp/"pack.csv");
    const auto told = runDemPack(tmp, args);
    EXPECT_EQ(told.first, 0) << told.second;
    EXPECT_NE(told.second.find("demPack: deposition settling: step "),
              std::string::npos) << told.second;
    EXPECT_NE(told.second.find(" left\n"), std::string::npos) << told.second;
    const auto quiet = runDemPack(tmp, args + " --quiet");
    EXPECT_EQ(quiet.first, 0) << quiet.second;
    EXPECT_EQ(quiet.second.find("settling"), std::string::npos)
        << quiet.second;
}


// The default deposition comes to rest and reports its porosity, the same
// file on 1 and 2 threads
TEST(DemPack, defaultDepositionWritesAPacking)
{
    const TempDir tmp;
    const std::string args = "--method deposition -n 50 -d 2e-3 -o ";
    const auto one = runDemPack(tmp, args + (tmp/"one.csv"),
                                "OMP_NUM_THREADS=1");
    EXPECT_EQ(one.first, 0) << one.second;
    EXPECT_NE(one.second.find("porosity = "), std::string::npos) << one.second;
    EXPECT_NE(one.second.find("deposition"), std::string::npos) << one.second;
    const auto two = runDemPack(tmp, args + (tmp/"two.csv"),
                                "OMP_NUM_THREADS=2");
    EXPECT_EQ(two.first, 0) << two.second;
    std::vector<Vec2> x;
    std::vector<double> d;
    readCsv(tmp/"one.csv", x, d);
    EXPECT_EQ(x.size(), 50u);
    std::ifstream a(tmp/"one.csv"), b(tmp/"two.csv");
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    EXPECT_EQ(sa.str(), sb.str());
}
#endif
