/*---------------------------------------------------------------------------*\
    TestCsvFile.cpp -- io::readCsvFile (src/io/csvReader.hpp): a file is
    read and parsed, what is not a regular non-empty file is refused with
    the path named, parse errors name file and line; the CsvOptions
    (comment lines, implicit header).
\*---------------------------------------------------------------------------*/
#include "csvReader.hpp"

#include "../common/TempDir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using testSupport::TempDir;

namespace
{

//- The message of reading path, "" if it reads
std::string errorOf(const fs::path& path, const io::CsvOptions& opt = {})
{
    try
    {
        io::readCsvFile(path.string(), opt);
    }
    catch (const io::CsvError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace


TEST(CsvFile, readsAFile)
{
    const TempDir tmp;
    std::ofstream(tmp.path() / "a.csv") << "x,y\n1,2\n3,4\n";
    const io::CsvTable t = io::readCsvFile((tmp.path() / "a.csv").string());
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[1][0], "3");
    EXPECT_EQ(t.rowLines[1], 3u);
}

TEST(CsvFile, refusesMissingEmptyAndDirectory)
{
    const TempDir tmp;
    const fs::path missing = tmp.path() / "missing.csv";
    EXPECT_EQ(errorOf(missing), missing.string() + ": no such file");
    const fs::path empty = tmp.path() / "empty.csv";
    std::ofstream(empty).close();
    EXPECT_EQ(errorOf(empty), empty.string() + ": empty file");
    const fs::path dir = tmp.path() / "dir.csv";
    fs::create_directory(dir);
    EXPECT_EQ(errorOf(dir), dir.string() + ": not a regular file");
    // Blank lines only: no header
    const fs::path blank = tmp.path() / "blank.csv";
    std::ofstream(blank) << "\n  \n";
    EXPECT_EQ(errorOf(blank), blank.string() + ":2: empty file: no header line");
}

TEST(CsvFile, parseErrorsNameFileAndLine)
{
    const TempDir tmp;
    const fs::path f = tmp.path() / "ragged.csv";
    std::ofstream(f) << "x,y\n1,2\n3\n";
    EXPECT_EQ(errorOf(f), f.string() + ":3: 1 cells, but the header has 2 columns");
}

TEST(CsvFile, commentLinesAndImplicitHeader)
{
    const io::CsvOptions opt{'#', {"x", "y", "d", "u"}};
    // '#' lines are skipped like blank ones (line numbers kept)
    const io::CsvTable c = io::parseCsv("# packing\nx,d\n# note\n1,2\n", opt);
    EXPECT_EQ(c.header, (std::vector<std::string>{"x", "d"}));
    EXPECT_EQ(c.rowLines.at(0), 4u);
    // A first line of numbers: no header, the first names of the list
    const io::CsvTable n = io::parseCsv("1,2,3\n4,5,6\n", opt);
    EXPECT_EQ(n.header, (std::vector<std::string>{"x", "y", "d"}));
    EXPECT_EQ(n.headerLine, 0u);
    ASSERT_EQ(n.rows.size(), 2u);
    EXPECT_EQ(n.rowLines[0], 1u);
    EXPECT_THROW(io::parseCsv("1,2,3,4,5\n", opt), io::CsvError);
    // Without the options the strict rules stand: '#' is a header cell
    EXPECT_EQ(io::parseCsv("# a\n1\n").header.at(0), "# a");
}
