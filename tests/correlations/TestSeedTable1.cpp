/*---------------------------------------------------------------------------*\
    TestSeedTable1.cpp -- reproduces the analytic and Di Felice columns of
    Table 1 of the seed paper (validation/seedTable1/README.md, transcribed to
    validation/seedTable1/table1.csv; conventions in validation/seedTable1/README.md).

    Read at run time from validation/seedTable1/table1.csv, the repository copy of
    validation/seedTable1/table1.csv (the tests run in the
    repository root).  A missing file is a FAILURE, not a skip.

    Setup (README): domain L x H = 0.08 m x 0.02 m, unit depth; water
    rho = 1000 kg/m3, mu = 1e-3 Pa s; g = 9.81 m/s2; dP = rho g i L;
    A = H x 1 m.  Hydrodynamic diameter d_h = 0.85 d;
    eps = 1 - N pi d_h^2/4/(L H); interstitial u = U/eps.

    Findings (by tests/reference/seedTable1Check.py, asserted below):
    - analytic total = A dP to the printed 2 decimals for 26 rows; rows 3, 4,
      9, 10 are above A dP by 0.066, 0.218, 0.108, 0.310 (1e-2 N), i.e.
      +0.105, +0.198, +0.098, +0.198 %.
    - analytic drag = total - N (pi d_h^2/4) dP/L (= eps A dP; the pressure-
      gradient force on the disks of HYDRODYNAMIC diameter d_h; with d it
      matches 1 row of 30).  With total = A dP (and the printed total for
      rows 3, 4, 9, 10) it matches 26 rows; rows 18, 20, 21, 22 deviate by
      +0.0063, -0.0192, -0.0361, -0.0530; rows 20-22 (d = 1 mm) imply
      N = 578.6 +- 2.3, 579.3 +- 1.3, 579.5 +- 0.9 instead of 570.
    - Di Felice drag column: the README's evaluation (no sqrt in Cd,
      interstitial Re, eps^(1-chi), d = d_h, sum over N) reproduces 28 rows
      within 0.005e-5 N (half a printed unit).  Row 28 misses by 8e-5 of a
      printed unit (2.09492 vs 2.10) but is reproduced once the rounding of
      the printed velocity (98.39 +- 0.005 e-4 m/s) is taken into account,
      as are all other 28 rows; row 20 is off by a factor 14.
\*---------------------------------------------------------------------------*/

#include "dragLaws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{

const char* const table1Path = "validation/seedTable1/table1.csv";

constexpr double L = 0.08, H = 0.02, rho = 1000.0, mu = 1e-3, g = 9.81;
// half a printed unit plus floating-point slack (the numbers are O(100))
constexpr double halfUnit = 0.005 + 1e-9;

struct Row
{
    int sample;
    std::string porosityLabel;
    double d, i, U;             // d [m], gradient [-], superficial U [m/s]
    double total, drag;         // analytic columns [1e-2 N]
    double lbmDrag;             // [1e-2 N]
    double diFeliceDrag;        // [1e-5 N]
    int N;
    double dh, eps, u;          // hydrodynamic diameter, porosity, interstitial u
};

int particleCount(double d, const std::string& label)
{
    // README: 332, 215, 144, 70 for d = 2 mm at labels 0.53, 0.70, 0.80, 0.90;
    // 570, 63, 35 for d = 1, 3, 4 mm
    if (std::abs(d - 0.002) < 1e-9)
    {
        static const std::map<std::string, int> n{{"0.53", 332}, {"0.70", 215}, {"0.80", 144}, {"0.90", 70}};
        const auto it = n.find(label);
        return it == n.end() ? -1 : it->second;
    }
    if (std::abs(d - 0.001) < 1e-9) return 570;
    if (std::abs(d - 0.003) < 1e-9) return 63;
    if (std::abs(d - 0.004) < 1e-9) return 35;
    return -1;
}

std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ','))
    {
        f.push_back(x);
    }
    return f;
}

//- Reads the table; on any problem returns an empty vector and sets err
std::vector<Row> readTable1(std::string& err)
{
    std::ifstream in(table1Path);
    if (!in)
    {
        err = std::string("cannot open ") + table1Path
            + " (the seed paper's Table 1; run the test from the repository root)";
        return {};
    }
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> head = splitCsv(line);
    std::map<std::string, std::size_t> col;
    for (std::size_t k = 0; k < head.size(); ++k)
    {
        col[head[k]] = k;
    }
    for (const char* c : {"sample", "porosity", "d_p_m", "gradient", "velocity_1e-4_m_s",
                          "analytic_total_1e-2N", "analytic_drag_1e-2N", "lbm_drag_1e-2N",
                          "difelice_drag_1e-5N"})
    {
        if (!col.count(c))
        {
            err = std::string("column '") + c + "' missing in " + table1Path;
            return {};
        }
    }
    std::vector<Row> rows;
    while (std::getline(in, line))
    {
        if (line.empty()) continue;
        const std::vector<std::string> f = splitCsv(line);
        if (f.size() != head.size())
        {
            err = "malformed line: " + line;
            return {};
        }
        Row r;
        r.sample = std::stoi(f[col["sample"]]);
        r.porosityLabel = f[col["porosity"]];
        r.d = std::stod(f[col["d_p_m"]]);
        r.i = std::stod(f[col["gradient"]]);
        r.U = std::stod(f[col["velocity_1e-4_m_s"]])*1e-4;
        r.total = std::stod(f[col["analytic_total_1e-2N"]]);
        r.drag = std::stod(f[col["analytic_drag_1e-2N"]]);
        r.lbmDrag = std::stod(f[col["lbm_drag_1e-2N"]]);
        r.diFeliceDrag = std::stod(f[col["difelice_drag_1e-5N"]]);
        r.N = particleCount(r.d, r.porosityLabel);
        if (r.N < 0)
        {
            err = "no particle count for row " + std::to_string(r.sample);
            return {};
        }
        r.dh = 0.85*r.d;
        r.eps = 1.0 - r.N*corr::pi*r.dh*r.dh/4.0/(L*H);
        r.u = corr::superficialToInterstitial(r.U, r.eps);
        rows.push_back(r);
    }
    return rows;
}

double AdP_1e2N(const Row& r) { return H*rho*g*r.i*L*100.0; }

//- Pressure-gradient force N V_p dP/L on the disks of diameter dp [1e-2 N]
double pressureForce_1e2N(const Row& r, double dp) { return r.N*corr::diskArea(dp)*rho*g*r.i*100.0; }

//- Seed's Di Felice drag on the packing [1e-5 N], superficial velocity U
double seedDiFelice_1e5N(const Row& r, double U)
{
    const corr::FlowState s{r.eps, U/r.eps, r.dh, rho, mu};
    return r.N*corr::diFelice(s, corr::DiFeliceCoeffs{true}).force*1e5;
}

const std::set<int> deviantTotalRows{3, 4, 9, 10};

// Fixture: every test needs the table; a missing table fails each test
class Table1 : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string err;
        rows_ = readTable1(err);
        ASSERT_TRUE(err.empty()) << err;
        ASSERT_EQ(rows_.size(), 30u) << table1Path << " must have the 30 rows of Table 1";
    }
    const Row& row(int sample) const { return rows_.at(sample - 1); }
    std::vector<Row> rows_;
};

} // namespace


TEST_F(Table1, porosities_withHydrodynamicDiameter_asInREADME)
{
    // README: d = 2 mm packings have eps = 0.52902, 0.69500, 0.79572, 0.90070
    EXPECT_NEAR(row(1).eps, 0.52902, 5e-6);
    EXPECT_NEAR(row(6).eps, 0.69500, 5e-6);
    EXPECT_NEAR(row(11).eps, 0.79572, 5e-6);
    EXPECT_NEAR(row(15).eps, 0.90070, 5e-6);
    for (const Row& r : rows_)
    {
        // every porosity label within 0.01 of the computed porosity
        EXPECT_NEAR(r.eps, std::stod(r.porosityLabel), 0.01) << "row " << r.sample;
    }
}

TEST_F(Table1, analyticTotal_equalsAdP_toPrintedPrecision_exceptRows3_4_9_10)
{
    int matched = 0;
    for (const Row& r : rows_)
    {
        if (deviantTotalRows.count(r.sample)) continue;
        EXPECT_NEAR(r.total, AdP_1e2N(r), halfUnit) << "row " << r.sample;
        ++matched;
    }
    EXPECT_EQ(matched, 26);
    // A dP at i = 0.001 is 0.015696 N (README: 0.0157 N)
    EXPECT_NEAR(AdP_1e2N(row(1)), 1.5696, 1e-12);
}

TEST_F(Table1, analyticTotal_rows3_4_9_10_exceedAdP_asDocumented)
{
    // printed - A dP in 1e-2 N (A dP is exact in decimal: 15.696 i/0.01);
    // README: "0.1-0.2 % above A dP"
    const std::map<int, double> excess{{3, 0.066}, {4, 0.218}, {9, 0.108}, {10, 0.310}};
    for (const auto& [s, e] : excess)
    {
        const Row& r = row(s);
        EXPECT_GT(r.total - AdP_1e2N(r), halfUnit) << "row " << s << " now matches A dP";
        EXPECT_NEAR(r.total - AdP_1e2N(r), e, 1e-9) << "row " << s;
        const double rel = (r.total - AdP_1e2N(r))/AdP_1e2N(r);
        EXPECT_GT(rel, 0.0009) << "row " << s;
        EXPECT_LT(rel, 0.0021) << "row " << s;
    }
}

TEST_F(Table1, analyticDrag_isTotalMinusPressureForceOnHydrodynamicDisks)
{
    // drag = T - N (pi d_h^2/4) dP/L with T = A dP (T = printed total for the
    // rows whose total deviates: the drag inherits it); rows 18, 20-22 deviate
    const std::set<int> deviantDragRows{18, 20, 21, 22};
    int matched = 0, matchedWithD = 0;
    for (const Row& r : rows_)
    {
        const double T = deviantTotalRows.count(r.sample) ? r.total : AdP_1e2N(r);
        if (std::abs(r.drag - (T - pressureForce_1e2N(r, r.d))) <= halfUnit) ++matchedWithD;
        if (deviantDragRows.count(r.sample)) continue;
        EXPECT_NEAR(r.drag, T - pressureForce_1e2N(r, r.dh), halfUnit) << "row " << r.sample;
        // equivalently eps A dP, (1 - eps) A dP being N V_p dP/L (not for the
        // rows 3, 4, 9, 10, whose total is not A dP)
        if (!deviantTotalRows.count(r.sample))
        {
            EXPECT_NEAR(r.drag, r.eps*AdP_1e2N(r), halfUnit) << "row " << r.sample;
        }
        ++matched;
    }
    EXPECT_EQ(matched, 26);
    // with the nominal diameter d only row 15 (tiny forces) happens to match
    EXPECT_EQ(matchedWithD, 1);
}

TEST_F(Table1, analyticDrag_rows18_20_21_22_deviateAsFound)
{
    // printed drag - (A dP - N pi d_h^2/4 dP/L) [1e-2 N], computed by table1d.py
    const std::map<int, double> dev{{18, 0.0063}, {20, -0.0192}, {21, -0.0361}, {22, -0.0530}};
    for (const auto& [s, e] : dev)
    {
        const Row& r = row(s);
        const double got = r.drag - (AdP_1e2N(r) - pressureForce_1e2N(r, r.dh));
        EXPECT_GT(std::abs(got), halfUnit) << "row " << s << " now matches";
        EXPECT_NEAR(got, e, 1e-4) << "row " << s;       // dev values rounded to 1e-4
    }
    // d = 1 mm rows 20-22: the N implied by the drag column, with its
    // uncertainty from the printed rounding (+-0.005), excludes N = 570
    for (int s : {20, 21, 22})
    {
        const Row& r = row(s);
        const double perParticle = pressureForce_1e2N(r, r.dh)/r.N;
        const double Nimplied = (AdP_1e2N(r) - r.drag)/perParticle;
        const double dN = 0.005/perParticle;
        EXPECT_GT(Nimplied - dN, 570.0) << "row " << s;
        EXPECT_NEAR(Nimplied, 579.0, 1.0) << "row " << s;
    }
}

TEST_F(Table1, diFeliceDrag_seedEvaluation_reproducesAllRowsBut20And28_toPrintedPrecision)
{
    // corr::diFelice with seedPaperEvaluation = true, d = d_h, sphere force [N]
    // taken as the disk force [N/m] (sphereAsDisk), summed over N particles
    int matched = 0;
    for (const Row& r : rows_)
    {
        if (r.sample == 20 || r.sample == 28) continue;
        EXPECT_NEAR(seedDiFelice_1e5N(r, r.U), r.diFeliceDrag, halfUnit) << "row " << r.sample;
        ++matched;
    }
    EXPECT_EQ(matched, 28);
}

TEST_F(Table1, diFeliceDrag_row28_missesByInputRoundingOnly)
{
    // computed 2.09492 vs printed 2.10: 0.00508 > 0.005 (refvalues: table1d.py)
    const Row& r = row(28);
    EXPECT_NEAR(seedDiFelice_1e5N(r, r.U) - r.diFeliceDrag, -0.00508, 2e-5);
    // the printed velocity 98.39e-4 stands for [98.385, 98.395]e-4: at the top
    // of that interval the computed value rounds to the printed 2.10
    const double hi = seedDiFelice_1e5N(r, r.U + 0.005e-4);
    EXPECT_GE(hi, r.diFeliceDrag - 0.005);
}

TEST_F(Table1, diFeliceDrag_allRowsBut20_consistentWithinInputAndOutputRounding)
{
    // The interval of values for U in [U - 0.005e-4, U + 0.005e-4] (velocity
    // printed to 2 decimals) must intersect [printed - 0.005, printed + 0.005]
    for (const Row& r : rows_)
    {
        if (r.sample == 20) continue;
        const double a = seedDiFelice_1e5N(r, r.U - 0.005e-4);
        const double b = seedDiFelice_1e5N(r, r.U + 0.005e-4);
        const double lo = std::min(a, b), hi = std::max(a, b);
        EXPECT_TRUE(hi >= r.diFeliceDrag - halfUnit && lo <= r.diFeliceDrag + halfUnit)
            << "row " << r.sample << ": [" << lo << ", " << hi << "] vs " << r.diFeliceDrag;
    }
}

TEST_F(Table1, diFeliceDrag_row20_isInconsistent)
{
    // README: row 20's empirical columns correspond to a different gradient
    const Row& r = row(20);
    EXPECT_NEAR(seedDiFelice_1e5N(r, r.U), 1.306, 1e-3);
    EXPECT_GT(seedDiFelice_1e5N(r, r.U)/r.diFeliceDrag, 10.0);
}

TEST_F(Table1, diFeliceDrag_printSeedVersusCorrectFormula)
{
    // Printed for the record, not asserted against the paper:
    //   seed     the paper's evaluation (sphere force as disk force, d_h)
    //   correct  Di Felice (1994) with sqrt, superficial Re, eps^(2-chi), same
    //            naive sphereAsDisk use
    //   perSolV  correct law, perSolidVolume disk conversion (3K/(2 d_h)) [N/m]
    //   LBM      the paper's LBM drag column
    std::cout << "  row   eps      u[mm/s]     seed[1e-5N] correct[1e-5N] perSolV[1e-5N/m]    LBM[1e-5N]\n";
    for (const Row& r : rows_)
    {
        const corr::FlowState s{r.eps, r.u, r.dh, rho, mu};
        const double seed = seedDiFelice_1e5N(r, r.U);
        const corr::DragResult sph = corr::diFelice(s);
        const double correct = r.N*sph.force*1e5;
        const double perSolV = r.N*corr::sphereToDisk(sph, s, corr::PorosityMapping::none,
                                                      corr::DiskForce::perSolidVolume).force*1e5;
        std::cout << std::setw(5) << r.sample << std::fixed << std::setprecision(5)
                  << std::setw(9) << r.eps << std::setw(12) << r.u*1e3
                  << std::setw(14) << seed << std::setw(14) << correct
                  << std::setw(17) << perSolV << std::setw(14) << r.lbmDrag*1e3 << '\n';
        std::cout.unsetf(std::ios::fixed);
        EXPECT_TRUE(std::isfinite(correct) && correct > 0.0) << "row " << r.sample;
        EXPECT_NE(seed, correct) << "row " << r.sample;
    }
}
