/*---------------------------------------------------------------------------*\
    TestCsvReader.cpp -- unit tests of dragCalc's pure parts: the strict CSV
    reader (csvReader.hpp) and the Table 1 conventions (table1.hpp)
\*---------------------------------------------------------------------------*/

#include "csvReader.hpp"
#include "table1.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace dragCalc;
using namespace io;
using namespace seed;

namespace
{

//- The CsvError line of parsing text (0 if it parses)
std::size_t errorLine(const std::string& text, std::string* msg = nullptr)
{
    try
    {
        parseCsv(text);
    }
    catch (const CsvError& e)
    {
        if (msg)
        {
            *msg = e.what();
        }
        return e.line();
    }
    return 0;
}

} // namespace


// * * * * * * * * * * * * * * * * CSV reader  * * * * * * * * * * * * * * * //

TEST(CsvReader, headerAndRows_cellsTrimmed_lineNumbersCountBlankLines)
{
    const CsvTable t = parseCsv("a, b ,c\n\n1,2,3\n  \n 4 ,5,\t6\n");
    ASSERT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(t.headerLine, 1u);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0], (std::vector<std::string>{"1", "2", "3"}));
    EXPECT_EQ(t.rows[1], (std::vector<std::string>{"4", "5", "6"}));
    EXPECT_EQ(t.rowLines, (std::vector<std::size_t>{3, 5}));
    EXPECT_EQ(t.column("b"), std::optional<std::size_t>(1));
    EXPECT_FALSE(t.column("d"));
}

TEST(CsvReader, crlfBomAndMissingFinalNewline_accepted)
{
    const CsvTable t = parseCsv("\xEF\xBB\xBFx,y\r\n1,2\r\n3,4");
    ASSERT_EQ(t.header, (std::vector<std::string>{"x", "y"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0][1], "2");
    EXPECT_EQ(t.rows[1][1], "4");
}

TEST(CsvReader, headerOnly_hasNoRows)
{
    const CsvTable t = parseCsv("x,y\n");
    EXPECT_EQ(t.header.size(), 2u);
    EXPECT_TRUE(t.rows.empty());
}

TEST(CsvReader, emptyCellsInRows_kept)
{
    const CsvTable t = parseCsv("x,y,z\n,,\n");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0], (std::vector<std::string>{"", "", ""}));
}

TEST(CsvReader, emptyOrBlankText_isAnErrorAtLine1)
{
    std::string msg;
    EXPECT_EQ(errorLine("", &msg), 1u);
    EXPECT_NE(msg.find("empty file"), std::string::npos) << msg;
    EXPECT_GE(errorLine("\n \n\t\n"), 1u);
}

TEST(CsvReader, wrongCellCount_namesTheLine)
{
    std::string msg;
    EXPECT_EQ(errorLine("a,b\n1,2\n1,2,3\n", &msg), 3u);
    EXPECT_NE(msg.find("3 cells"), std::string::npos) << msg;
    EXPECT_EQ(errorLine("a,b\n1\n"), 2u);
}

TEST(CsvReader, quotes_areRejected)
{
    std::string msg;
    EXPECT_EQ(errorLine("a,b\n\"1,5\",2\n", &msg), 2u);
    EXPECT_NE(msg.find("quoted"), std::string::npos) << msg;
}

TEST(CsvReader, badHeader_duplicateOrEmptyName)
{
    std::string msg;
    EXPECT_EQ(errorLine("a,b,a\n", &msg), 1u);
    EXPECT_NE(msg.find("duplicate column 'a'"), std::string::npos) << msg;
    EXPECT_EQ(errorLine("\na,,c\n", &msg), 2u);
    EXPECT_NE(msg.find("column 2 has no name"), std::string::npos) << msg;
}

TEST(CsvReader, parseNumber_wholeCellFiniteOnly)
{
    EXPECT_EQ(parseNumber("1e-3"), std::optional<double>(1e-3));
    EXPECT_EQ(parseNumber("+2"), std::optional<double>(2.0));
    EXPECT_EQ(parseNumber("-0.5"), std::optional<double>(-0.5));
    EXPECT_EQ(parseNumber(".25"), std::optional<double>(0.25));
    EXPECT_EQ(parseNumber("1000"), std::optional<double>(1000.0));
    for (const char* bad : {"", "+", "abc", "1.0x", "1,5", "nan", "inf", "-inf", "1e999",
                            "+-1", "0x10", " 1"})
    {
        EXPECT_FALSE(parseNumber(bad)) << "'" << bad << "'";
    }
}


// * * * * * * * * * * * * * * * Table 1 conventions * * * * * * * * * * * * //

TEST(Table1, particleCounts_fromPorosityLabelAndDiameter)
{
    EXPECT_EQ(table1ParticleCount(0.53, 0.002), std::optional<int>(332));
    EXPECT_EQ(table1ParticleCount(0.70, 0.002), std::optional<int>(215));
    EXPECT_EQ(table1ParticleCount(0.80, 0.002), std::optional<int>(144));
    EXPECT_EQ(table1ParticleCount(0.90, 0.002), std::optional<int>(70));
    EXPECT_EQ(table1ParticleCount(0.80, 0.001), std::optional<int>(570));
    EXPECT_EQ(table1ParticleCount(0.80, 0.003), std::optional<int>(63));
    EXPECT_EQ(table1ParticleCount(0.80, 0.004), std::optional<int>(35));
    EXPECT_FALSE(table1ParticleCount(0.70, 0.001));
    EXPECT_FALSE(table1ParticleCount(0.60, 0.002));
}

TEST(Table1, porosities_matchReferenceReadme)
{
    // validation/seedTable1/README.md: 0.52902, 0.69500, 0.79572, 0.90070
    const double dh = 0.85*0.002;
    EXPECT_NEAR(table1Porosity(332, dh), 0.52902, 5e-6);
    EXPECT_NEAR(table1Porosity(215, dh), 0.69500, 5e-6);
    EXPECT_NEAR(table1Porosity(144, dh), 0.79572, 5e-6);
    EXPECT_NEAR(table1Porosity(70, dh), 0.90070, 5e-6);
}

TEST(Table1, median_oddEvenEmpty)
{
    EXPECT_EQ(median({3, 1, 2}), 2.0);
    EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
    EXPECT_TRUE(std::isnan(median({})));
}

TEST(Table1, lawList_everyDefaultableLawPlusPaperDiFelice)
{
    std::vector<std::string> skipped;
    const auto laws = table1Laws(skipped);
    EXPECT_EQ(skipped, (std::vector<std::string>{"none", "powerLaw"}));
    EXPECT_EQ(laws.size(), corr::dragLawSpecs().size() - 2 + 1);
    EXPECT_EQ(laws.back().label, "DiFelice(paper)");
    EXPECT_EQ(laws.back().disk.diskForce, corr::DiskForce::sphereAsDisk);
}

TEST(Table1, paperDiFeliceEvaluation_reproducesPaperColumn)
{
    std::ifstream in(TABLE1_CSV);
    ASSERT_TRUE(in.good()) << "cannot read " << TABLE1_CSV;
    std::stringstream ss;
    ss << in.rdbuf();
    const auto rows = readTable1(parseCsv(ss.str()));
    ASSERT_EQ(rows.size(), 30u);
    std::vector<std::string> skipped;
    const auto laws = table1Laws(skipped, {"DiFelice"});
    ASSERT_EQ(laws.size(), 2u);
    const Table1Law& paper = laws[1];
    ASSERT_TRUE(paper.paperCheck);
    int matched = 0;
    for (const auto& r : rows)
    {
        // the paper prints 2 decimals in 1e-5 N; row 20 is inconsistent
        const double F = table1Drag(paper, r)/1e-5;
        const double P = r.paperDiFeliceDrag/1e-5;
        if (r.sample == 20)
        {
            EXPECT_GT(std::abs(F - P), 0.5);
            continue;
        }
        EXPECT_NEAR(F, P, 0.0051) << "sample " << r.sample;
        ++matched;
    }
    EXPECT_EQ(matched, 29);
}
