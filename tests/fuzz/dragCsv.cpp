/*---------------------------------------------------------------------------*\
    dragCsv.cpp -- fuzz harness: the drag tools' CSV inputs on the same
    fuzzed bytes: dragCalc csv (dragCalc::runCsv, input and output files in
    the temporary directory; the first byte picks the law and geometry),
    dragFit csv (dragFit::csvPoints and both fits) and the seed's Table 1
    reader (seed::readTable1, as dragFit table1 and dragCalc table1 read
    it).  Their refusals are expected: dragCalc::InputError,
    dragFit::InputError, io::CsvError and the fit's invalid_argument (too
    few or invalid points); anything else escaping, a crash or a sanitizer
    report is a finding.
\*---------------------------------------------------------------------------*/
#include "fuzzSupport.hpp"

#include "cliInput.hpp"
#include "commands.hpp"
#include "fitInput.hpp"

#include <CLI/CLI.hpp>

namespace
{

//- The law options as the command line leaves them with no option given
//  (evalOptions asks the CLI11 options whether they were given)
dragCalc::LawOptions defaultLawOptions()
{
    static CLI::App app;
    static dragCalc::LawOptions o;
    static const bool added = (dragCalc::addLawOptions(&app, o), true);
    (void)added;
    return o;
}

void dragCalcCsv(std::uint8_t pick, const std::string& input)
{
    dragCalc::CsvOptions o;
    o.law = defaultLawOptions();
    const char* models[] = {"DiFelice", "Ergun", "powerLaw", "proposed2D"};
    o.law.model = models[pick % 4];
    if (o.law.model == "powerLaw")
    {
        o.law.coeffs = {"a=28.2", "b=-7.25", "c=-1"};
    }
    o.law.dimension = (pick & 4) ? "2D" : "native";
    o.input = input;
    o.output = fuzz::tempDir().file("dragCalcOut.csv");
    try
    {
        dragCalc::runCsv(o);
    }
    catch (const dragCalc::InputError&)
    {
    }
}

void dragFitCsv(const std::string& input)
{
    try
    {
        const std::vector<dragFit::FitPoint> pts = dragFit::csvPoints(input);
        dragFit::fitPowerLaw(pts);
        dragFit::fitPowerLaw(pts, -1.0);
    }
    catch (const dragFit::InputError&)
    {
    }
    catch (const std::invalid_argument&)
    {
    }
}

void table1(const std::string& s)
{
    try
    {
        seed::readTable1(io::parseCsv(s));
    }
    catch (const io::CsvError&)
    {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
    {
        return 0;
    }
    const std::string s = fuzz::text(data + 1, size - 1);
    const std::string input = fuzz::writeTemp("drag.csv", s);
    dragCalcCsv(data[0], input);
    dragFitCsv(input);
    table1(s);
    return 0;
}
