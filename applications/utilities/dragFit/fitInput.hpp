/*---------------------------------------------------------------------------*\
    fitInput.hpp -- dragFit's input readers: the seed's Table 1 and the
    generic CSV of resolved data, as fit points (header-only, C++17).  Kept
    out of dragFit.cpp so that the fuzz harness tests/fuzz/dragCsv.cpp
    runs the same code.
\*---------------------------------------------------------------------------*/
#pragma once

#include "powerLawFit.hpp"

#include "csvReader.hpp"
#include "seedTable1.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dragFit
{

struct InputError : std::runtime_error { using std::runtime_error::runtime_error; };

inline std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw InputError("cannot read '" + path + "'");
    }
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline io::CsvTable readTable(const std::string& path)
{
    try
    {
        return io::parseCsv(readFile(path));
    }
    catch (const io::CsvError& e)
    {
        throw InputError(path + ":" + std::to_string(e.line()) + ": " + e.what());
    }
}

//- C_D and Re of one disk from its drag per unit depth F [N/m]
inline FitPoint point(double alphaF, double u, double d, double rho, double mu, double F)
{
    return FitPoint{alphaF, rho*u*d/mu, F/(0.5*rho*u*u*d)};
}

//- The seed's Table 1: per-particle LBM drag on each packing
inline std::vector<FitPoint> table1Points(const std::string& path, const std::string& diameter)
{
    const io::CsvTable t = readTable(path);
    std::vector<seed::Table1Row> rows;
    try
    {
        rows = seed::readTable1(t);
    }
    catch (const io::CsvError& e)
    {
        throw InputError(path + ":" + std::to_string(e.line()) + ": " + e.what());
    }
    const seed::Table1Setup setup;
    std::vector<FitPoint> pts;
    for (const seed::Table1Row& r : rows)
    {
        const corr::FlowState s = seed::table1State(r, setup);   // d = d_h
        const double d = diameter == "dh" ? s.d : r.d;
        pts.push_back(point(s.alphaF, s.slip, d, s.rho, s.mu, r.lbmDrag/r.N));
    }
    return pts;
}

//- Generic CSV of resolved data
inline std::vector<FitPoint> csvPoints(const std::string& path)
{
    const io::CsvTable t = readTable(path);
    auto col = [&](const char* name) -> std::optional<std::size_t> { return t.column(name); };
    for (const char* name : {"alphaF", "d", "rho", "mu", "force"})
    {
        if (!col(name))
        {
            throw InputError
            (
                path + ":" + std::to_string(t.headerLine) + ": missing column '" + name
              + "' (needed: alphaF d rho mu force and u_interstitial or u_superficial)"
            );
        }
    }
    const auto ui = col("u_interstitial"), us = col("u_superficial");
    if (bool(ui) == bool(us))
    {
        throw InputError
        (
            path + ":" + std::to_string(t.headerLine)
          + ": give exactly one of the columns u_interstitial, u_superficial"
        );
    }
    std::vector<FitPoint> pts;
    for (std::size_t k = 0; k < t.rows.size(); ++k)
    {
        auto num = [&](std::size_t c)
        {
            const std::string at = path + ":" + std::to_string(t.rowLines[k]) + ": ";
            double v = 0;
            try
            {
                v = io::cellNumber(t, k, c);
            }
            catch (const io::CsvError& e)
            {
                throw InputError(at + e.what());
            }
            if (!(v > 0))
            {
                throw InputError
                (
                    at + "column '" + t.header[c] + "': " + t.rows[k][c] + " must be > 0"
                );
            }
            return v;
        };
        const double alphaF = num(*col("alphaF"));
        if (alphaF > 1)
        {
            throw InputError
            (
                path + ":" + std::to_string(t.rowLines[k]) + ": column 'alphaF': "
              + t.rows[k][*col("alphaF")] + " is outside (0, 1]"
            );
        }
        const double u = ui ? num(*ui) : corr::superficialToInterstitial(num(*us), alphaF);
        pts.push_back
        (
            point(alphaF, u, num(*col("d")), num(*col("rho")), num(*col("mu")),
                  num(*col("force")))
        );
    }
    return pts;
}

} // namespace dragFit
