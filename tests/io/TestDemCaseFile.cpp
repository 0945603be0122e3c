/*---------------------------------------------------------------------------*\
    TestDemCaseFile.cpp -- the DEM case reader (src/dem/io/CaseInput) over
    the shared validator: problems of keys and of values all at once, each
    line led by the file when read from one; the particle file through
    io::readCsvFile (directory refused, bad cell located).
\*---------------------------------------------------------------------------*/
#include "io/CaseInput.hpp"

#include <nlohmann/json.hpp>

#include "../common/TempDir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace
{

json validCase()
{
    return json::parse(R"({
        "domain": {"min": [0, 0], "max": [0.02, 0.02]},
        "timeStep": 2e-6,
        "materials": [{"name": "glass", "density": 2500}],
        "contactLaws": [{"materials": ["glass", "glass"],
            "model": "linearSpringDashpot", "collisionTime": 1e-4,
            "restitution": 0.5, "friction": 0.3}],
        "particles": {"file": "p.csv"}
    })");
}

std::string errorOf(const json& j, const fs::path& dir)
{
    try
    {
        dem::CaseInput::fromJson(j.dump(), dir.string());
    }
    catch (const dem::InputError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace


TEST(DemCaseFile, everyKeyProblemAtOnceLedByTheFile)
{
    const testSupport::TempDir tmp;
    const fs::path& dir = tmp.path();
    json j = validCase();
    j["timestep"] = 1e-6;
    j["materials"][0]["density"] = -1;
    j["contactLaws"][0]["restitution"] = "high";
    j["particles"]["materal"] = "glass";
    const fs::path f = dir / "case.json";
    std::ofstream(f) << j.dump(2);
    std::string e;
    try
    {
        dem::CaseInput::fromFile(f.string());
    }
    catch (const dem::InputError& err)
    {
        e = err.what();
    }
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 3) << e;  // 4 lines
    for (const std::string part : {
        ": unknown key 'timestep'; did you mean 'timeStep'?",
        ": materials[0].density: -1 is out of range (0, inf]",
        ": contactLaws[0].restitution: must be a number",
        ": particles: unknown key 'materal'; did you mean 'material'?"})
    {
        EXPECT_NE(e.find(f.string() + part), std::string::npos)
            << part << " in\n" << e;
    }
}

TEST(DemCaseFile, valueProblemsAtOnce)
{
    const testSupport::TempDir tmp;
    const fs::path& dir = tmp.path();
    std::ofstream(dir / "p.csv") << "x,y,d\n0.005,0.005,0.002\n";
    json j = validCase();
    j["domain"]["max"] = json::array({-1, 0.02});
    j["contactLaws"][0]["materials"][1] = "glas";
    j["contactLaws"][0]["youngsModulus"] = 1e8;
    const std::string e = errorOf(j, dir);
    for (const char* part : {"domain.max: must exceed domain.min",
        "contactLaws[0].materials: unknown material 'glas'; did you mean "
        "'glass'?"})
    {
        EXPECT_NE(e.find(part), std::string::npos) << part << " in\n" << e;
    }
}

TEST(DemCaseFile, particleFileThroughTheCsvReader)
{
    const testSupport::TempDir tmp;
    const fs::path& dir = tmp.path();
    fs::create_directory(dir / "p.csv");
    const std::string dirError = errorOf(validCase(), dir);
    EXPECT_NE(dirError.find("particles.file: " + (dir / "p.csv").string()
              + ": not a regular file"), std::string::npos) << dirError;
    fs::remove(dir / "p.csv");
    std::ofstream(dir / "p.csv") << "id,x,y,d\n1,0.005,0.005,0.002\n"
                                      "2,0.010,abc,0.002\n";
    const std::string cellError = errorOf(validCase(), dir);
    EXPECT_NE(cellError.find("p.csv line 3: column 'y': 'abc' is not a finite "
              "number"), std::string::npos) << cellError;
    std::ofstream(dir / "p.csv") << "id,x,y,d\n1,0.005,0.005,0.002\n";
    EXPECT_EQ(errorOf(validCase(), dir), "");
}


// A number beyond double (1e999) is an InputError, not the JSON library's
// bare exception.
TEST(DemCaseFile, numberOverflowIsAnInputError)
{
    std::string text = validCase().dump();
    text.replace(text.find("2e-06"), 5, "1e999");
    try
    {
        dem::CaseInput::fromJson(text, ".");
        FAIL() << "1e999 accepted";
    }
    catch (const dem::InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("1e999"), std::string::npos)
            << e.what();
    }
}
