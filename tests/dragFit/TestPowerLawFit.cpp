/*---------------------------------------------------------------------------*\
    TestPowerLawFit.cpp -- GoogleTest of dragFit's least-squares fit of
    C_D = a eps^b Re^c (applications/utilities/dragFit/powerLawFit.hpp) and of
    the dragFit command line.
\*---------------------------------------------------------------------------*/

#include "powerLawFit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <sys/wait.h>

using namespace dragFit;

namespace
{

// Exact power-law data on a grid of porosities and Reynolds numbers
std::vector<FitPoint> exactData(double a, double b, double c)
{
    std::vector<FitPoint> pts;
    for (double eps : {0.5, 0.6, 0.7, 0.8, 0.9})
    {
        for (double Re : {0.1, 1.0, 10.0})
        {
            pts.push_back({eps, Re, powerLawCd(a, b, c, eps, Re)});
        }
    }
    return pts;
}

// A temporary path unique to the running test (ctest runs tests in parallel)
std::string tmpPath(const std::string& name)
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return ::testing::TempDir() + "dragFit_" + info->name() + "_" + name;
}

int runDragFit(const std::string& args, std::string& out)
{
    const std::string outFile = tmpPath("stdout");
    const std::string cmd =
        std::string("'" DRAGFIT_BIN "' ") + args + " >'" + outFile + "' 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(outFile);
    std::stringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // End anonymous namespace


TEST(PowerLawFit, recoversExactCoefficients_cFree)
{
    // Noise-free data: least squares reproduces the generating law to
    // round-off (1e-10 relative allows for the QR's conditioning)
    const PowerLawFit f = fitPowerLaw(exactData(28.2087, -7.25, -1.0));
    EXPECT_NEAR(f.a.value, 28.2087, 1e-10*28.2087);
    EXPECT_NEAR(f.b.value, -7.25, 1e-10*7.25);
    EXPECT_NEAR(f.c.value, -1.0, 1e-10);
    EXPECT_NEAR(f.r2Log, 1.0, 1e-12);
    EXPECT_NEAR(f.r2Linear, 1.0, 1e-12);
    EXPECT_EQ(f.n, 15u);
    EXPECT_EQ(f.dof, 12u);
}

TEST(PowerLawFit, recoversExactCoefficients_cFixed)
{
    const PowerLawFit f = fitPowerLaw(exactData(12.0, -3.5, -0.8), -0.8);
    EXPECT_NEAR(f.a.value, 12.0, 1e-10*12.0);
    EXPECT_NEAR(f.b.value, -3.5, 1e-10*3.5);
    EXPECT_TRUE(f.c.fixed);
    EXPECT_EQ(f.c.value, -0.8);
    EXPECT_EQ(f.dof, 13u);
}

TEST(PowerLawFit, wrongFixedC_leavesResidualsAndLowersR2)
{
    const PowerLawFit f = fitPowerLaw(exactData(12.0, -3.5, -0.8), -1.0);
    EXPECT_LT(f.r2Log, 0.999);
    EXPECT_GT(f.rmsLog, 0.01);
}

TEST(PowerLawFit, confidenceIntervals_coverTruthAndScaleWithNoise)
{
    // ln C_D with Gaussian noise of sd 0.05, fixed seed (deterministic).  The
    // 95 % intervals must contain the truth here and shrink with less noise.
    std::mt19937 gen(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    std::vector<FitPoint> pts = exactData(28.2087, -7.25, -1.0), quiet = pts;
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
        const double e = noise(gen);
        pts[i].Cd *= std::exp(e);
        quiet[i].Cd *= std::exp(0.1*e);
    }
    const PowerLawFit f = fitPowerLaw(pts), g = fitPowerLaw(quiet);
    EXPECT_LE(f.a.ciLow, 28.2087);  EXPECT_GE(f.a.ciHigh, 28.2087);
    EXPECT_LE(f.b.ciLow, -7.25);    EXPECT_GE(f.b.ciHigh, -7.25);
    EXPECT_LE(f.c.ciLow, -1.0);     EXPECT_GE(f.c.ciHigh, -1.0);
    // noise x 0.1 -> standard errors x 0.1 (the design matrix is the same)
    EXPECT_NEAR(g.b.stdError/f.b.stdError, 0.1, 1e-9);
    // rms residual of ln C_D is of the order of the noise sd
    EXPECT_GT(f.rmsLog, 0.02);
    EXPECT_LT(f.rmsLog, 0.08);
}

TEST(PowerLawFit, tQuantile_isStudentTNotNormal)
{
    // With 3 points and 2 parameters (1 dof) the 97.5 % t quantile is 12.706
    // (tables, e.g. Abramowitz & Stegun 26.10); the CI half-width of b over
    // its standard error must be that, not the normal 1.96
    const std::vector<FitPoint> pts{{0.5, 1, 100.0}, {0.7, 1, 30.0}, {0.9, 1, 11.0}};
    const PowerLawFit f = fitPowerLaw(pts, -1.0);
    EXPECT_NEAR((f.b.ciHigh - f.b.value)/f.b.stdError, 12.7062, 1e-4);
}

TEST(PowerLawFit, singlePorosity_isRejectedAsUndetermined)
{
    std::vector<FitPoint> pts{{0.8, 1, 10}, {0.8, 2, 6}, {0.8, 4, 3}, {0.8, 8, 1.6}};
    EXPECT_THROW(fitPowerLaw(pts), std::invalid_argument);
}

TEST(PowerLawFit, tooFewOrInvalidPoints_areRejected)
{
    EXPECT_THROW(fitPowerLaw({{0.5, 1, 2}, {0.6, 2, 1}, {0.7, 3, 1}}), std::invalid_argument);
    EXPECT_THROW
    (
        fitPowerLaw({{0.5, 1, 2}, {1.2, 2, 1}, {0.7, 3, 1}, {0.8, 4, 1}}),
        std::invalid_argument
    );
    EXPECT_THROW
    (
        fitPowerLaw({{0.5, 1, 2}, {0.6, 2, -1}, {0.7, 3, 1}, {0.8, 4, 1}}),
        std::invalid_argument
    );
}

TEST(DragFitCli, seedTable1_matchesIndependentFit)
{
    // Reference: tests/reference/seedTable1Fit.py (normal equations in pure
    // Python): free a = 20.30257262, b = -7.73833695, c = -0.896982399,
    // R2 = 0.9921451483; c = -1: a = 29.14971602, b = -7.194633272,
    // R2 = 0.98792648.  Printed to 6 significant digits.
    std::string out;
    ASSERT_EQ(runDragFit("table1 -i '" TABLE1_CSV "'", out), 0) << out;
    EXPECT_NE(out.find("a = 20.3026"), std::string::npos) << out;
    EXPECT_NE(out.find("b = -7.73834"), std::string::npos) << out;
    EXPECT_NE(out.find("c = -0.896982"), std::string::npos) << out;
    EXPECT_NE(out.find("R^2 of ln C_D = 0.9921"), std::string::npos) << out;
    EXPECT_NE(out.find("a = 29.1497"), std::string::npos) << out;
    EXPECT_NE(out.find("b = -7.19463"), std::string::npos) << out;
    EXPECT_NE(out.find("R^2 of ln C_D = 0.9879"), std::string::npos) << out;
}

TEST(DragFitCli, writesPowerLawCoeffsDictionary)
{
    const std::string file = tmpPath("powerLawCoeffs");
    std::remove(file.c_str());
    std::string out;
    ASSERT_EQ(runDragFit("table1 -i '" TABLE1_CSV "' -o '" + file + "'", out), 0) << out;
    std::ifstream in(file);
    ASSERT_TRUE(in.good());
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    EXPECT_NE(text.find("powerLawCoeffs\n{"), std::string::npos) << text;
    EXPECT_NE(text.find("a               29.149716"), std::string::npos) << text;
    EXPECT_NE(text.find("c               -1;"), std::string::npos) << text;
}

TEST(DragFitCli, badInput_exit1_nothingWritten)
{
    const std::string badCsv = tmpPath("bad.csv");
    {
        std::ofstream bad(badCsv);
        bad << "alphaF,d,rho,mu,u_interstitial\n0.8,0.002,1000,0.001,0.001\n";
    }
    const std::string file = tmpPath("noCoeffs");
    std::remove(file.c_str());
    std::string out;
    EXPECT_EQ(runDragFit("csv -i '" + badCsv + "' -o '" + file + "'", out), 1);
    EXPECT_NE(out.find("missing column 'force'"), std::string::npos) << out;
    EXPECT_FALSE(std::ifstream(file).good());
}

TEST(DragFitCli, usageErrors_exit2)
{
    std::string out;
    EXPECT_EQ(runDragFit("table1 --diameter radius", out), 2);
    EXPECT_NE(out.find("dragFit: error:"), std::string::npos) << out;
    EXPECT_EQ(runDragFit("", out), 2);
}

// --fix-c nan (or inf) is a usage error, not a dictionary of NaNs
TEST(DragFitCli, fixCMustBeFinite_exit2)
{
    const std::string file = tmpPath("nanCoeffs");
    std::remove(file.c_str());
    std::string out;
    for (const char* v : {"nan", "inf", "-1x"})
    {
        EXPECT_EQ(runDragFit(std::string("table1 --fix-c ") + v + " -o '" + file
                             + "'", out), 2) << v;
        EXPECT_NE(out.find("not a finite number"), std::string::npos) << out;
    }
    EXPECT_FALSE(std::ifstream(file).good());
}
