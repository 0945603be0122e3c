/*---------------------------------------------------------------------------*\
    demCase.cpp -- fuzz harness: the DEM case reader
    (dem::CaseInput::fromJson) on the fuzzed text.  The base directory
    holds a small valid particle file, pack.csv, which a case may name.
    InputError (the reader's refusal) is the expected outcome of bad
    input; anything else escaping, a crash or a sanitizer report is a
    finding.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "io/CaseInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::string dir = []
    {
        fuzz::writeTemp("pack.csv", "x,y,d\n0.01,0.01,0.002\n0.02,0.01,0.002\n");
        return fuzz::tempDir().path().string();
    }();
    try
    {
        dem::CaseInput::fromJson(fuzz::text(data, size), dir, "case.json");
    }
    catch (const dem::InputError&)
    {
    }
    return 0;
}
