/*---------------------------------------------------------------------------*\
    particleCsv.cpp -- fuzz harness: the particle CSV readers on the same
    fuzzed bytes: io::parseCsv (strict rules, and the lbm particle file's
    relaxations) with every cell through io::cellNumber, the lbmImb2D
    particle file (lbm::readParticleCsv) and the DEM one (dem::readCsv),
    the last two from a file in the temporary directory.  Their refusals
    (CsvError, CaseError, InputError) are expected; anything else escaping,
    a crash or a sanitizer report is a finding.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "csvReader.hpp"
#include "io/CaseConfig.hpp"
#include "packing/Packing.hpp"

namespace
{

void parseAndReadCells(const std::string& s, const io::CsvOptions& opt)
{
    try
    {
        const io::CsvTable t = io::parseCsv(s, opt);
        for (std::size_t k = 0; k < t.rows.size(); ++k)
        {
            for (std::size_t c = 0; c < t.header.size(); ++c)
            {
                try { io::cellNumber(t, k, c); } catch (const io::CsvError&) {}
            }
        }
    }
    catch (const io::CsvError&)
    {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string s = fuzz::text(data, size);
    parseAndReadCells(s, io::CsvOptions{});
    parseAndReadCells(s, io::CsvOptions{'#', {"x", "y", "d", "u", "v", "omega"}});
    const std::string path = fuzz::writeTemp("particles.csv", s);
    try
    {
        lbm::readParticleCsv(path);
    }
    catch (const lbm::CaseError&)
    {
    }
    try
    {
        std::vector<dem::Vec2> x;
        std::vector<double> d;
        dem::readCsv(path, x, d);
    }
    catch (const dem::InputError&)
    {
    }
    return 0;
}
