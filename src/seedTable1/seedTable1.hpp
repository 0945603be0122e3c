/*---------------------------------------------------------------------------*\
    seedTable1.hpp -- the seed paper's Table 1: its packings, flow states and
    columns, read from validation/seedTable1/table1.csv (header-only, C++17,
    framework-free; used by dragCalc, dragFit and the tests)

Description
    Conventions recovered from the table (validation/seedTable1/README.md):
      N       particles per packing, from (porosity label, d): d = 2 mm
              0.53 0.70 0.80 0.90 -> 332 215 144 70; d = 1, 3, 4 mm -> 570,
              63, 35 (the only counts consistent with the table)
      d_h     hydrodynamic diameter = factor*d (factor 0.85)
      eps     1 - N pi d_h^2/4/(L H), L = 0.08 m, H = 0.02 m
      u       U/eps, interstitial; U = velocity column * 1e-4 m/s
      fluid   rho = 1000 kg/m3, mu = 1e-3 Pa s
\*---------------------------------------------------------------------------*/
#pragma once

#include "csvReader.hpp"
#include "dragConventions.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace seed
{

using namespace io;


struct Table1Setup
{
    double length = 0.08;       //!< domain length L [m]
    double height = 0.02;       //!< domain height H [m]
    double rho = 1000.0;        //!< [kg/m3]
    double mu = 1e-3;           //!< [Pa s]
    double hydrodynamicFactor = 0.85;   //!< d_h/d
};

//- One row of table1.csv, SI units
struct Table1Row
{
    std::size_t line = 0;       //!< line in the CSV file
    int sample = 0;
    double porosityLabel = 0;   //!< the paper's nominal porosity
    double d = 0;               //!< particle diameter [m]
    double gradient = 0;        //!< hydraulic gradient i
    double U = 0;               //!< superficial velocity [m/s]
    double lbmDrag = 0;         //!< paper's LBM drag on the packing [N/m]
    double paperDiFeliceDrag = 0;   //!< paper's Di Felice column [N/m]
    int N = 0;                  //!< particle count
};

//- Particle count of a Table 1 packing, or nullopt if not in the table
inline std::optional<int> table1ParticleCount(double porosityLabel, double d)
{
    auto near = [](double a, double b) { return std::abs(a - b) <= 1e-6*std::abs(b); };
    if (near(d, 0.002))
    {
        const double labels[] = {0.53, 0.70, 0.80, 0.90};
        const int counts[] = {332, 215, 144, 70};
        for (int k = 0; k < 4; ++k)
        {
            if (std::abs(porosityLabel - labels[k]) < 1e-6)
            {
                return counts[k];
            }
        }
        return std::nullopt;
    }
    if (std::abs(porosityLabel - 0.80) > 1e-6)
    {
        return std::nullopt;
    }
    if (near(d, 0.001)) return 570;
    if (near(d, 0.003)) return 63;
    if (near(d, 0.004)) return 35;
    return std::nullopt;
}

//- Area porosity of N disks of hydrodynamic diameter dh in the domain
inline double table1Porosity(int N, double dh, const Table1Setup& setup = {})
{
    return 1.0 - N*corr::diskArea(dh)/(setup.length*setup.height);
}

//- Flow state of one disk of a Table 1 packing
inline corr::FlowState table1State(const Table1Row& r, const Table1Setup& setup = {})
{
    const double dh = setup.hydrodynamicFactor*r.d;
    const double eps = table1Porosity(r.N, dh, setup);
    return corr::FlowState
    {
        eps, corr::superficialToInterstitial(r.U, eps), dh, setup.rho, setup.mu
    };
}

//- Rows of table1.csv; throws CsvError naming line and column
inline std::vector<Table1Row> readTable1(const CsvTable& t)
{
    auto col = [&](const char* name)
    {
        const auto c = t.column(name);
        if (!c)
        {
            throw CsvError(t.headerLine, std::string("missing column '") + name + "'");
        }
        return *c;
    };
    const std::size_t cSample = col("sample");
    const std::size_t cPor = col("porosity");
    const std::size_t cD = col("d_p_m");
    const std::size_t cGrad = col("gradient");
    const std::size_t cU = col("velocity_1e-4_m_s");
    const std::size_t cLbm = col("lbm_drag_1e-2N");
    const std::size_t cDf = col("difelice_drag_1e-5N");

    std::vector<Table1Row> rows;
    for (std::size_t k = 0; k < t.rows.size(); ++k)
    {
        const auto& cells = t.rows[k];
        const std::size_t line = t.rowLines[k];
        auto num = [&](std::size_t c) { return cellNumber(t, k, c); };
        Table1Row r;
        r.line = line;
        r.sample = static_cast<int>(std::lround(num(cSample)));
        r.porosityLabel = num(cPor);
        r.d = num(cD);
        r.gradient = num(cGrad);
        r.U = num(cU)*1e-4;
        r.lbmDrag = num(cLbm)*1e-2;
        r.paperDiFeliceDrag = num(cDf)*1e-5;
        const auto N = table1ParticleCount(r.porosityLabel, r.d);
        if (!N)
        {
            throw CsvError
            (
                line, "no known particle count for porosity " + cells[cPor]
              + " and d = " + cells[cD] + " m"
            );
        }
        r.N = *N;
        // Positive values only: a zero velocity or drag would make every
        // ratio of the comparison meaningless
        if (!(r.U > 0.0) || !(r.lbmDrag > 0.0) || !(r.d > 0.0) || !(r.gradient > 0.0))
        {
            throw CsvError
            (
                line, "velocity, LBM drag, diameter and gradient must be > 0"
            );
        }
        rows.push_back(r);
    }
    return rows;
}

} // namespace seed
