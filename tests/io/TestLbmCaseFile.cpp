/*---------------------------------------------------------------------------*\
    TestLbmCaseFile.cpp -- the lbmImb2D case reader (src/lbm/io/CaseConfig)
    over the shared validator: a case file's problems all at once, each
    line led by the file; the particle file refused when it is a directory
    or empty, with its path named.
\*---------------------------------------------------------------------------*/
#include "io/CaseConfig.hpp"

#include "../common/TempDir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{

const char* caseText = R"({
    "domain": {"lengthX": 0.004, "lengthY": 0.002, "spacing": 1e-4,
               "boundaryX": "periodic"},
    "fluid": {"density": 1000, "kinematicViscosity": 1e-6},
    "flow": {"hydraulicGradient": 0.001},
    "particles": {"file": "p.csv"},
    "run": {"maxSteps": 100}
})";

std::string readError(const fs::path& file)
{
    try
    {
        lbm::readCase(file.string());
    }
    catch (const lbm::CaseError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace


TEST(LbmCaseFile, everyProblemOnItsLineLedByTheFile)
{
    const testSupport::TempDir tmp;
    const fs::path& dir = tmp.path();
    const fs::path f = dir / "case.json";
    std::ofstream(f) << R"({
        "domain": {"lengthX": 0.004, "lengthY": 0.002, "spacing": -1,
                   "boundry": "wall"},
        "fluid": {"density": 1000},
        "flow": {"hydraulicGradient": 0.001},
        "lattice": {"kernel": "AB"},
        "run": {"maxSteps": 0}
    })";
    const std::string e = readError(f);
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 5) << e;
    for (const std::string part : {
        ": unknown key 'domain.boundry'; did you mean 'boundaryX'?",
        ": 'domain.spacing' = -1 is outside (0, inf]",
        ": missing required key 'fluid.kinematicViscosity'",
        ": 'lattice.kernel' = 'AB' is not valid; did you mean 'AA'?",
        ": 'run.maxSteps' = 0 is outside [1, inf]"})
    {
        EXPECT_NE(e.find(f.string() + part), std::string::npos)
            << part << " in\n" << e;
    }
}

TEST(LbmCaseFile, particleFileRefusedWhenDirectoryOrEmpty)
{
    const testSupport::TempDir tmp;
    const fs::path& dir = tmp.path();
    const fs::path f = dir / "case.json";
    std::ofstream(f) << caseText;
    fs::create_directory(dir / "p.csv");
    EXPECT_NE(readError(f).find((dir / "p.csv").string()
              + ": not a regular file"), std::string::npos) << readError(f);
    fs::remove(dir / "p.csv");
    std::ofstream(dir / "p.csv").close();
    EXPECT_NE(readError(f).find((dir / "p.csv").string() + ": empty file"),
              std::string::npos) << readError(f);
    // A header-less file with a ragged row: file and line named
    std::ofstream(dir / "p.csv") << "0.001,0.001,5e-4\n0.003,0.001\n";
    EXPECT_NE(readError(f).find((dir / "p.csv").string() + ":2: 2 cells"),
              std::string::npos) << readError(f);
    std::ofstream(dir / "p.csv") << "x,y,d\n0.001,0.001,5e-4\n";
    EXPECT_EQ(readError(f), "");
}


// A number beyond double (1e999) is refused as a case error naming the
// file, not as the JSON library's bare exception.
TEST(LbmCaseFile, numberOverflowNamesTheFile)
{
    const testSupport::TempDir tmp;
    const fs::path file = tmp.path() / "case.json";
    std::string text = caseText;
    text.replace(text.find("100}"), 3, "1e999");
    std::ofstream(file) << text;
    const std::string e = readError(file);
    EXPECT_NE(e.find(file.string() + ": case file is not valid JSON"),
              std::string::npos) << e;
    EXPECT_NE(e.find("1e999"), std::string::npos) << e;
}


// A lattice beyond int or beyond the machine's memory is refused before
// anything is allocated, with the cells and the memory it needs
TEST(LbmCaseFile, latticeTooLargeRefusedBeforeAllocating)
{
    const testSupport::TempDir tmp;
    const fs::path file = tmp.path() / "case.json";
    std::string text = caseText;
    const std::string dom = R"("lengthX": 0.004, "lengthY": 0.002)";
    // 1e6 x 1e6 cells: more than int
    text.replace(text.find(dom), dom.size(), R"("lengthX": 100, "lengthY": 100)");
    std::ofstream(file) << text;
    std::string e = readError(file);
    EXPECT_NE(e.find("1e+06 x 1e+06 cells; each of nx, ny and nx*ny must not"
                     " exceed 2147483647"), std::string::npos) << e;
    // 4e4 x 4e4 = 1.6e9 cells fit int but not memory (>= 190 GiB)
    const double have = double(::sysconf(_SC_PHYS_PAGES))
        *double(::sysconf(_SC_PAGE_SIZE));
    if (have > 1.6e9*120.0)
    {
        GTEST_SKIP() << "this machine has the memory for 1.6e9 cells";
    }
    text = caseText;
    text.replace(text.find(dom), dom.size(), R"("lengthX": 4, "lengthY": 4)");
    std::ofstream(file) << text;
    e = readError(file);
    EXPECT_NE(e.find("40000 x 40000 cells need at least"), std::string::npos) << e;
    EXPECT_NE(e.find("GiB (lattice.kernel AA), more than this machine's"),
              std::string::npos) << e;
}
