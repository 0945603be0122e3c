/*---------------------------------------------------------------------------*\
    TestDragCalcCli.cpp -- end-to-end tests of the built dragCalc binary
    (path DRAGCALC_BIN from CMake), each run in a fresh temporary directory
\*---------------------------------------------------------------------------*/

#include "csvReader.hpp"
#include "dragLaws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace
{

struct RunResult
{
    int code;
    std::string out;
    std::string err;
};

std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void spit(const fs::path& p, const std::string& text)
{
    std::ofstream(p, std::ios::binary) << text;
}

//- Coefficients that make every law buildable (powerLaw has required ones)
std::string coeffArgs(const std::string& law)
{
    return law == "powerLaw" ? " -c a=28.2087 b=-7.25 c=-1" : "";
}

class DragCalcCli : public ::testing::Test
{
protected:
    void SetUp() override
    {
        std::string templ = (fs::temp_directory_path()/"dragCalcTest.XXXXXX").string();
        ASSERT_NE(::mkdtemp(templ.data()), nullptr);
        dir_ = templ;
    }

    void TearDown() override
    {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    //- Runs dragCalc with args (shell words) in dir_
    RunResult run(const std::string& args) const
    {
        const std::string cmd =
            "cd '" + dir_.string() + "' && '" DRAGCALC_BIN "' " + args
          + " >stdout.txt 2>stderr.txt";
        const int status = std::system(cmd.c_str());
        RunResult r;
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = slurp(dir_/"stdout.txt");
        r.err = slurp(dir_/"stderr.txt");
        fs::remove(dir_/"stdout.txt");
        fs::remove(dir_/"stderr.txt");
        return r;
    }

    void copyFixture(const std::string& name, const std::string& as) const
    {
        fs::copy_file(fs::path(DRAGCALC_FIXTURES)/name, dir_/as);
    }

    //- Names of the files in dir_ (to catch left-over temporary files)
    std::vector<std::string> files() const
    {
        std::vector<std::string> v;
        for (const auto& e : fs::directory_iterator(dir_))
        {
            v.push_back(e.path().filename().string());
        }
        std::sort(v.begin(), v.end());
        return v;
    }

    //- Expects exit 1 with 'dragCalc: error: in.csv:<line>: ...<text>' and
    //  no out.csv (none before), then an unchanged pre-existing out.csv
    void expectBadInput(const std::string& fixture, int line, const std::string& text)
    {
        copyFixture(fixture, "in.csv");
        RunResult r = run("csv -m Ergun -i in.csv -o out.csv");
        EXPECT_EQ(r.code, 1) << r.err;
        const std::string prefix = "dragCalc: error: in.csv:" + std::to_string(line) + ": ";
        EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
        EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
        EXPECT_EQ(files(), (std::vector<std::string>{"in.csv"}));

        const std::string old = "previous,content\n1,2\n";
        spit(dir_/"out.csv", old);
        r = run("csv -m Ergun -i in.csv -o out.csv");
        EXPECT_EQ(r.code, 1);
        EXPECT_EQ(slurp(dir_/"out.csv"), old);
        EXPECT_EQ(files(), (std::vector<std::string>{"in.csv", "out.csv"}));
    }

    fs::path dir_;
};

//- Last n cells of the line-th line (0 = header) of CSV text
std::vector<std::string> lastCells(const std::string& text, std::size_t line, std::size_t n)
{
    const io::CsvTable t = io::parseCsv(text);
    const auto& cells = line == 0 ? t.header : t.rows.at(line - 1);
    return std::vector<std::string>(cells.end() - n, cells.end());
}

} // namespace


// * * * * * * * * * * * * * * * * * Usage * * * * * * * * * * * * * * * * * //

TEST_F(DragCalcCli, help_exit0_documentsExitCodes)
{
    const RunResult r = run("--help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("Exit codes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2  usage error"), std::string::npos) << r.out;
}

TEST_F(DragCalcCli, noSubcommandOrBadOption_exit2)
{
    EXPECT_EQ(run("").code, 2);
    EXPECT_EQ(run("list --bogus").code, 2);
    EXPECT_EQ(run("point -m WenYu --alphaF 0.5").code, 2);      // required options missing
    EXPECT_EQ(run("point -m WenYu --alphaF x --d 1e-3 --u 0.1 --velocity interstitial"
                  " --rho 1000 --mu 1e-3").code, 2);
    EXPECT_EQ(run("point -m WenYu --alphaF 0.5 --d 1e-3 --u 0.1 --velocity sideways"
                  " --rho 1000 --mu 1e-3").code, 2);
    // disk options without --dimension 2D
    const RunResult r = run("point -m WenYu --alphaF 0.5 --d 1e-3 --u 0.1 --velocity"
                            " interstitial --rho 1000 --mu 1e-3 --disk-force sphereAsDisk");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--dimension 2D"), std::string::npos) << r.err;
}

TEST_F(DragCalcCli, unknownModel_exit2_listsValidNames)
{
    for (const std::string cmd :
         {"point -m NoSuchLaw --alphaF 0.5 --d 1e-3 --u 0.1 --velocity interstitial"
          " --rho 1000 --mu 1e-3",
          "csv -m NoSuchLaw -i in.csv -o out.csv"})
    {
        const RunResult r = run(cmd);
        EXPECT_EQ(r.code, 2) << cmd;
        EXPECT_NE(r.err.find("NoSuchLaw"), std::string::npos) << r.err;
        for (const auto& name : corr::dragLawNames())
        {
            EXPECT_NE(r.err.find(name), std::string::npos) << name << " not in: " << r.err;
        }
    }
    EXPECT_FALSE(fs::exists(dir_/"out.csv"));
}

TEST_F(DragCalcCli, unknownOrBadCoefficient_exit2)
{
    const std::string state =
        " --alphaF 0.5 --d 1e-3 --u 0.1 --velocity interstitial --rho 1000 --mu 1e-3";
    RunResult r = run("point -m WenYu -c m=2" + state);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unknown coefficient 'm'"), std::string::npos) << r.err;
    EXPECT_EQ(run("point -m WenYu -c n=abc" + state).code, 2);
    EXPECT_EQ(run("point -m WenYu -c n" + state).code, 2);
    r = run("point -m powerLaw" + state);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("required"), std::string::npos) << r.err;
}

TEST_F(DragCalcCli, list_everyLawWithGeometryAndCoefficients)
{
    const RunResult r = run("list");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const auto& spec : corr::dragLawSpecs())
    {
        EXPECT_NE(r.out.find(spec.name), std::string::npos) << spec.name;
        EXPECT_NE(r.out.find(spec.summary), std::string::npos) << spec.summary;
        for (const auto& c : spec.coeffs)
        {
            EXPECT_NE(r.out.find(c.name), std::string::npos) << c.name;
        }
    }
    EXPECT_NE(r.out.find("required"), std::string::npos);
}


// * * * * * * * * * * * * * * * * * point * * * * * * * * * * * * * * * * * //

TEST_F(DragCalcCli, point_textOutput_unitsFollowGeometry)
{
    const std::string state =
        " --alphaF 0.8 --d 2e-3 --u 0.01 --velocity interstitial --rho 1000 --mu 1e-3";
    RunResult r = run("point -m SchillerNaumann" + state);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("geometry  sphere"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" N s/m\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" N\n"), std::string::npos) << r.out;

    r = run("point -m SchillerNaumann --dimension 2D" + state);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("geometry  disk"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" N s/m2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" N/m\n"), std::string::npos) << r.out;

    // Ergun defines no Cd
    r = run("point -m Ergun" + state);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("Cd        none"), std::string::npos) << r.out;
}

TEST_F(DragCalcCli, point_matchesLibrary)
{
    const RunResult r = run("point -m DiFelice --format csv --alphaF 0.7 --d 1e-3 --u 0.05"
                            " --velocity interstitial --rho 1000 --mu 1e-3");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto cells = lastCells(r.out, 1, 6);
    const corr::DragResult ref = corr::diFelice({0.7, 0.05, 1e-3, 1000.0, 1e-3});
    EXPECT_EQ(cells[0], "sphere");
    EXPECT_NEAR(std::stod(cells[4]), ref.K, 1e-9*ref.K);
    EXPECT_NEAR(std::stod(cells[5]), ref.force, 1e-9*ref.force);
}

TEST_F(DragCalcCli, point_invalidValue_exit1_namesQuantity)
{
    const RunResult r = run("point -m WenYu --alphaF 1.5 --d 1e-3 --u 0.1 --velocity"
                            " interstitial --rho 1000 --mu 1e-3");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("alphaF"), std::string::npos) << r.err;
}


// * * * * * * * * * * * * * * * * * * csv * * * * * * * * * * * * * * * * * //

TEST_F(DragCalcCli, csv_resultsEqualPointResults_everyLawBothDimensions)
{
    copyFixture("states.csv", "in.csv");
    const io::CsvTable in = io::parseCsv(slurp(dir_/"in.csv"));
    for (const auto& law : corr::dragLawNames())
    {
        for (const std::string dim : {"native", "2D"})
        {
            const std::string opts = "-m " + law + coeffArgs(law) + " --dimension " + dim;
            const RunResult c = run("csv " + opts + " -i in.csv -o out.csv");
            ASSERT_EQ(c.code, 0) << opts << ": " << c.err;
            const std::string out = slurp(dir_/"out.csv");
            const io::CsvTable t = io::parseCsv(out);
            ASSERT_EQ(t.rows.size(), in.rows.size());
            EXPECT_EQ(lastCells(out, 0, 6),
                      (std::vector<std::string>{"geometry", "Re", "Cd", "CdEff", "K", "force"}));
            for (std::size_t k = 0; k < in.rows.size(); ++k)
            {
                // input columns copied through unchanged
                EXPECT_EQ(std::vector<std::string>(t.rows[k].begin(),
                                                   t.rows[k].begin() + in.header.size()),
                          in.rows[k]);
                const auto& row = in.rows[k];
                const RunResult p = run
                (
                    "point " + opts + " --format csv --alphaF " + row[1] + " --d " + row[2]
                  + " --u " + row[3] + " --velocity interstitial --rho " + row[4]
                  + " --mu " + row[5]
                );
                ASSERT_EQ(p.code, 0) << p.err;
                EXPECT_EQ(lastCells(p.out, 1, 6), lastCells(out, k + 1, 6))
                    << opts << ", row " << row[0];
            }
        }
    }
}

TEST_F(DragCalcCli, csv_superficialEqualsInterstitial)
{
    copyFixture("states.csv", "in.csv");
    const io::CsvTable in = io::parseCsv(slurp(dir_/"in.csv"));
    // Same states with U = alphaF u
    std::string sup = "label,alphaF,d,u_superficial,rho,mu\n";
    for (const auto& row : in.rows)
    {
        char U[64];
        std::snprintf(U, sizeof U, "%.17g", std::stod(row[1])*std::stod(row[3]));
        sup += row[0] + "," + row[1] + "," + row[2] + "," + U + "," + row[4] + "," + row[5] + "\n";
    }
    spit(dir_/"sup.csv", sup);
    for (const std::string law : {"WenYu", "DiFelice", "Beetstra", "proposed2D"})
    {
        ASSERT_EQ(run("csv -m " + law + " -i in.csv -o a.csv").code, 0);
        ASSERT_EQ(run("csv -m " + law + " -i sup.csv -o b.csv").code, 0);
        const io::CsvTable a = io::parseCsv(slurp(dir_/"a.csv"));
        const io::CsvTable b = io::parseCsv(slurp(dir_/"b.csv"));
        ASSERT_EQ(a.rows.size(), b.rows.size());
        for (std::size_t k = 0; k < a.rows.size(); ++k)
        {
            EXPECT_EQ(a.rows[k][6], b.rows[k][6]);      // geometry
            for (std::size_t c = 7; c < a.rows[k].size(); ++c)
            {
                const double x = std::stod(a.rows[k][c]);
                const double y = std::stod(b.rows[k][c]);
                if (std::isfinite(x))
                {
                    EXPECT_NEAR(x, y, 1e-8*std::abs(x)) << law << " row " << k << " col " << c;
                }
                else
                {
                    EXPECT_EQ(a.rows[k][c], b.rows[k][c]);
                }
            }
        }
    }
}

TEST_F(DragCalcCli, csv_outputToStdout)
{
    copyFixture("states.csv", "in.csv");
    const RunResult r = run("csv -m KochHill -i in.csv -o -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(io::parseCsv(r.out).rows.size(), 4u);
    EXPECT_EQ(files(), (std::vector<std::string>{"in.csv"}));
}

TEST_F(DragCalcCli, csv_overwritesExistingOutputOnSuccess)
{
    copyFixture("states.csv", "in.csv");
    spit(dir_/"out.csv", "old\n");
    ASSERT_EQ(run("csv -m Ergun -i in.csv -o out.csv").code, 0);
    EXPECT_EQ(io::parseCsv(slurp(dir_/"out.csv")).rows.size(), 4u);
    EXPECT_EQ(files(), (std::vector<std::string>{"in.csv", "out.csv"}));
}

TEST_F(DragCalcCli, csv_missingColumn)
{
    expectBadInput("missingColumn.csv", 1, "missing column 'rho'");
}

TEST_F(DragCalcCli, csv_nonNumericCell)
{
    expectBadInput("nonNumeric.csv", 3, "column 'u_interstitial': 'fast'");
}

TEST_F(DragCalcCli, csv_emptyFile)
{
    expectBadInput("empty.csv", 1, "empty file");
}

TEST_F(DragCalcCli, csv_invalidPorosity_namesQuantityAndValue)
{
    expectBadInput("invalidPorosity.csv", 4, "alphaF (porosity) = 1.2");
}

TEST_F(DragCalcCli, csv_bothVelocityColumns_rejected)
{
    spit(dir_/"in.csv", "alphaF,d,u_interstitial,u_superficial,rho,mu\n0.5,1e-3,1,0.5,1000,1e-3\n");
    const RunResult r = run("csv -m Ergun -i in.csv -o out.csv");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("exactly one"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_/"out.csv"));
}

TEST_F(DragCalcCli, csv_missingInputFile_exit1)
{
    const RunResult r = run("csv -m Ergun -i nothere.csv -o out.csv");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("nothere.csv"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_/"out.csv"));
}


// * * * * * * * * * * * * * * * * * table1  * * * * * * * * * * * * * * * * //

TEST_F(DragCalcCli, table1_printsEveryLaw_andWritesCsv)
{
    ASSERT_TRUE(fs::exists(TABLE1_CSV)) << "missing " << TABLE1_CSV;
    const RunResult r = run(std::string("table1 -i '") + TABLE1_CSV + "' --csv t1.csv");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const auto& name : corr::dragLawNames())
    {
        if (name == "none" || name == "powerLaw")
        {
            continue;
        }
        EXPECT_NE(r.out.find(" | " + name), std::string::npos) << name;
        EXPECT_NE(r.out.find("\n  " + name + " "), std::string::npos) << name << " summary";
    }
    EXPECT_NE(r.out.find("DiFelice(paper)"), std::string::npos);
    EXPECT_NE(r.out.find("Summary"), std::string::npos);
    EXPECT_NE(r.out.find("Not shown: none powerLaw"), std::string::npos);
    // readable width
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
    {
        EXPECT_LE(line.size(), 120u) << line;
    }

    const io::CsvTable t = io::parseCsv(slurp(dir_/"t1.csv"));
    EXPECT_EQ(t.rows.size(), 30u);
    EXPECT_TRUE(t.column("proposed2D_ratio_lbm"));
    EXPECT_TRUE(t.column("DiFelice_seedPaper_ratio_paper"));
}

TEST_F(DragCalcCli, table1_missingInput_exit1)
{
    const RunResult r = run("table1 -i nothere.csv");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("nothere.csv"), std::string::npos) << r.err;
}


// * * * * * * * * * * * * * * * Error formats  * * * * * * * * * * * * * * //

TEST_F(DragCalcCli, duplicateCoefficient_exit2)
{
    const RunResult r = run
    (
        "point -m WenYu -c n=1 -c n=2 --alphaF 0.8 --d 1e-3 --u 1e-3"
        " --velocity interstitial --rho 1000 --mu 1e-3"
    );
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("'n' given twice"), std::string::npos) << r.err;
}

TEST_F(DragCalcCli, commandLineErrors_carryTheDocumentedPrefix)
{
    // Scripts grep for 'dragCalc: error:'; CLI11's own messages get it too
    for (const std::string cmd :
         {"point -m WenYu --alphaF 0.8 --d 1e-3 --u abc --velocity interstitial"
          " --rho 1000 --mu 1e-3",
          "point -m WenYu"})
    {
        const RunResult r = run(cmd);
        EXPECT_EQ(r.code, 2) << cmd;
        EXPECT_EQ(r.err.rfind("dragCalc: error: ", 0), 0u) << r.err;
    }
}

TEST_F(DragCalcCli, table1_partialTable_warnsButRuns)
{
    std::ifstream in(TABLE1_CSV);
    ASSERT_TRUE(in.good()) << "cannot read " << TABLE1_CSV;
    std::ofstream out(dir_/"part.csv");
    std::string line;
    for (int k = 0; k < 4 && std::getline(in, line); ++k)
    {
        out << line << "\n";   // header + 3 rows
    }
    out.close();
    const RunResult r = run("table1 -i part.csv");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("has 3 rows"), std::string::npos) << r.err;
}
