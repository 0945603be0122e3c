/*---------------------------------------------------------------------------*\
    table1Command.cpp -- dragCalc table1: every law of the library on the
    seed paper's Table 1 packings against the paper's LBM drag; the run
    and its CSV output (the printed table is in table1Print.cpp)
\*---------------------------------------------------------------------------*/

#include "commands.hpp"

#include "cliInput.hpp"
#include "csvReader.hpp"
#include "table1Report.hpp"

#include <cstdio>

namespace dragCalc
{

namespace
{

using namespace io;

//- UsageError unless every -m names a law
void checkModels(const std::vector<std::string>& models)
{
    for (const auto& m : models)
    {
        try
        {
            corr::dragLawSpec(m);
        }
        catch (const std::invalid_argument& e)
        {
            throw UsageError(e.what());
        }
    }
}

//- The rows of the Table 1 file; warns unless there are the paper's 30
std::vector<Table1Row> loadRows(const std::string& input)
{
    const std::string text = readFile(input);
    std::vector<Table1Row> rows;
    try
    {
        rows = readTable1(parseCsv(text));
    }
    catch (const CsvError& ex)
    {
        throw atLine(input, ex.line(), ex.what());
    }
    if (rows.empty())
    {
        throw atLine(input, 1, "no data rows");
    }
    if (rows.size() != 30)
    {
        std::fprintf
        (
            stderr, "dragCalc: warning: %s has %zu rows; the seed paper's Table 1 has 30\n",
            displayName(input).c_str(), rows.size()
        );
    }
    return rows;
}

//- Flow state of every row and drag of every law on it
void computeDrag(Table1Results& t, const std::string& input)
{
    t.drag.assign(t.laws.size(), std::vector<double>(t.rows.size()));
    for (std::size_t j = 0; j < t.rows.size(); ++j)
    {
        t.states.push_back(table1State(t.rows[j], t.setup));
        for (std::size_t l = 0; l < t.laws.size(); ++l)
        {
            try
            {
                t.drag[l][j] = table1Drag(t.laws[l], t.rows[j], t.setup);
            }
            catch (const corr::InvalidInput& ex)
            {
                throw atLine(input, t.rows[j].line, ex.what());
            }
        }
    }
}

//- The CSV column name of a law
std::string csvName(const Table1Law& l)
{
    return l.paperCheck ? std::string("DiFelice_seedPaper") : l.label;
}

//- CSV line of row j
std::string csvRow(const Table1Results& t, std::size_t j)
{
    const Table1Row& r = t.rows[j];
    const corr::FlowState& s = t.states[j];
    std::string out =
        std::to_string(r.sample) + "," + formatNumber(r.porosityLabel) + ","
      + formatNumber(r.d) + "," + formatNumber(s.d) + "," + std::to_string(r.N) + ","
      + formatNumber(s.alphaF) + "," + formatNumber(r.gradient) + ","
      + formatNumber(r.U) + "," + formatNumber(s.slip) + ","
      + formatNumber(corr::ReInterstitial(s)) + "," + formatNumber(r.lbmDrag*1e2);
    for (std::size_t l = 0; l < t.laws.size(); ++l)
    {
        out += "," + formatNumber(t.drag[l][j]/t.laws[l].unit)
          + "," + formatNumber(t.drag[l][j]/r.lbmDrag);
        if (t.laws[l].paperCheck)
        {
            out += "," + formatNumber(r.paperDiFeliceDrag/t.laws[l].unit)
              + "," + formatNumber(t.drag[l][j]/r.paperDiFeliceDrag);
        }
    }
    return out + "\n";
}

} // namespace


std::string table1Csv(const Table1Results& t)
{
    std::string out =
        "sample,porosity_label,d_m,d_h_m,N,eps,gradient,U_m_s,u_m_s,Re,lbm_drag_1e-2N";
    for (const auto& l : t.laws)
    {
        const std::string unit = l.paperCheck ? "1e-5N" : "1e-2N";
        out += "," + csvName(l) + "_drag_" + unit + "," + csvName(l) + "_ratio_lbm";
        if (l.paperCheck)
        {
            out += ",paper_difelice_drag_1e-5N," + csvName(l) + "_ratio_paper";
        }
    }
    out += "\n";
    for (std::size_t j = 0; j < t.rows.size(); ++j)
    {
        out += csvRow(t, j);
    }
    return out;
}


int runTable1(const Table1Options& o)
{
    checkModels(o.models);
    Table1Results t;
    t.laws = table1Laws(t.skipped, o.models);
    if (t.laws.empty())
    {
        throw UsageError("table1: none of the selected laws can run with default coefficients");
    }
    t.rows = loadRows(o.input);
    t.setup.hydrodynamicFactor = o.factor;
    computeDrag(t, o.input);

    // CSV ('-': stdout, instead of the printed table)
    if (!o.csv.empty())
    {
        writeAtomically(o.csv, table1Csv(t));
    }
    if (o.csv == "-")
    {
        return exitOk;
    }
    printTable1(t, o.input);
    return exitOk;
}

} // namespace dragCalc
