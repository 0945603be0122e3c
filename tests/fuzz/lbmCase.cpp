/*---------------------------------------------------------------------------*\
    lbmCase.cpp -- fuzz harness: the lbmImb2D case file parser
    (lbm::parseCase) on the fuzzed text.  The case directory holds a small
    valid particle file, particles.csv, which a case may name.  CaseError
    (the reader's refusal) is the expected outcome of bad input; anything
    else escaping, a crash or a sanitizer report is a finding.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "io/CaseConfig.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::string dir = []
    {
        fuzz::writeTemp("particles.csv", "x,y,d\n0.001,0.001,0.0005\n");
        return fuzz::tempDir().path().string();
    }();
    try
    {
        lbm::parseCase(fuzz::text(data, size), dir, "case.json");
    }
    catch (const lbm::CaseError&)
    {
    }
    return 0;
}
