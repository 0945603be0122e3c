/*---------------------------------------------------------------------------*\
    csvCommand.cpp -- dragCalc csv: the 'point' evaluation for every row of
    a CSV file (columns alphaF d rho mu and u_interstitial or
    u_superficial; other columns are copied), written all or nothing
\*---------------------------------------------------------------------------*/

#include "commands.hpp"

#include "cliInput.hpp"
#include "csvReader.hpp"

#include <optional>
#include <string>
#include <utility>

namespace dragCalc
{

namespace
{

using namespace io;

//- The input columns the evaluation reads
struct CsvColumns
{
    std::size_t alpha, d, rho, mu;
    //- u_superficial or u_interstitial, whichever is given
    std::size_t u;
    bool superficial;
};

//- The input column a corr::validate message is about (by its wording)
std::string columnOfQuantity(const std::string& msg, const std::string& velocityColumn)
{
    const std::pair<const char*, std::string> map[] =
    {
        {"alphaF", "alphaF"}, {"slip speed", velocityColumn},
        {"particle diameter", "d"}, {"fluid density", "rho"}, {"dynamic viscosity", "mu"}
    };
    for (const auto& m : map)
    {
        if (msg.rfind(m.first, 0) == 0)
        {
            return m.second;
        }
    }
    return "";
}

//- The required columns; InputError (at the header line) if one is
//  missing, both velocities are given or an input clashes with an output
CsvColumns findColumns(const CsvTable& t, const std::string& input)
{
    auto need = [&](const char* name)
    {
        const auto c = t.column(name);
        if (!c)
        {
            throw atLine
            (
                input, t.headerLine,
                std::string("missing column '") + name
              + "' (required: alphaF d rho mu and u_interstitial or u_superficial)"
            );
        }
        return *c;
    };
    const std::size_t cAlpha = need("alphaF");
    const std::size_t cD = need("d");
    const std::size_t cRho = need("rho");
    const std::size_t cMu = need("mu");
    const auto cUi = t.column("u_interstitial");
    const auto cUs = t.column("u_superficial");
    if (bool(cUi) == bool(cUs))
    {
        throw atLine
        (
            input, t.headerLine,
            cUi ? "both u_interstitial and u_superficial given; give exactly one"
                : "missing column 'u_interstitial' or 'u_superficial' (give exactly one)"
        );
    }
    const bool superficial = bool(cUs);
    for (const char* rc : resultColumns)
    {
        if (t.column(rc))
        {
            throw atLine
            (
                input, t.headerLine,
                std::string("input column '") + rc + "' clashes with an output column;"
                " rename or drop it"
            );
        }
    }
    return {cAlpha, cD, cRho, cMu, superficial ? *cUs : *cUi, superficial};
}

//- The output line of row k: its cells, then the results
std::string resultRow
(
    const CsvTable& t, std::size_t k, const CsvColumns& c,
    const corr::DragLaw& law, const EvalOptions& e, const std::string& input
)
{
    const auto& cells = t.rows[k];
    const std::size_t line = t.rowLines[k];
    auto num = [&](std::size_t col)
    {
        try
        {
            return cellNumber(t, k, col);
        }
        catch (const CsvError& ex)
        {
            throw atLine(input, ex.line(), ex.what());
        }
    };
    const double alphaF = num(c.alpha);
    const double u = num(c.u);
    const corr::FlowState s
    {
        alphaF, c.superficial ? corr::superficialToInterstitial(u, alphaF) : u,
        num(c.d), num(c.rho), num(c.mu)
    };
    corr::DragResult r;
    try
    {
        r = evaluate(law, s, e);
    }
    catch (const corr::InvalidInput& ex)
    {
        std::string msg = ex.what();
        const std::string col = columnOfQuantity(msg, t.header[c.u]);
        if (!col.empty())
        {
            msg += " (column '" + col + "' = '" + cells[*t.column(col)] + "')";
        }
        throw atLine(input, line, msg);
    }
    std::string out;
    for (const auto& cell : cells)
    {
        out += cell + ",";
    }
    return out + resultCsvCells(r, s) + "\n";
}

} // namespace


int runCsv(const CsvOptions& o)
{
    const corr::DragLaw law = buildLaw(o.law);
    const EvalOptions e = evalOptions(o.law);

    const std::string text = readFile(o.input);
    CsvTable t;
    try
    {
        t = parseCsv(text);
    }
    catch (const CsvError& ex)
    {
        throw atLine(o.input, ex.line(), ex.what());
    }
    const CsvColumns c = findColumns(t, o.input);

    // Every row is computed before anything is written
    std::string out;
    for (std::size_t k = 0; k < t.header.size(); ++k)
    {
        out += t.header[k] + ",";
    }
    out += "geometry,Re,Cd,CdEff,K,force\n";
    for (std::size_t k = 0; k < t.rows.size(); ++k)
    {
        out += resultRow(t, k, c, law, e, o.input);
    }
    writeAtomically(o.output, out);
    return exitOk;
}

} // namespace dragCalc
