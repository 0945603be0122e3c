/*---------------------------------------------------------------------------*\
    dragCalcCore.hpp -- dragCalc: evaluation, number formatting and atomic
    output (header-only, C++17, framework-free)

Description
    The parts of dragCalc shared by its subcommands and kept out of main so
    that 'point' and 'csv' go through exactly the same code (their results
    are then identical to the last digit, which the tests check):
      evaluate()      one law, one state, native geometry or on a 2D disk
      formatNumber()  %.10g, with fixed spellings for NaN and inf
    (AtomicOutput, the all-or-nothing output file, is in src/io.)
\*---------------------------------------------------------------------------*/
#pragma once

#include "atomicOutput.hpp"
#include "dragLaws.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace dragCalc
{

using io::AtomicOutput;

//- Exit codes, documented in --help and README.md
enum ExitCode : int
{
    exitOk = 0,
    exitBadInput = 1,   //!< bad input data or I/O error
    exitUsage = 2       //!< bad option, unknown model or coefficient
};

//- Geometry the law is evaluated in
enum class Dimension
{
    native,     //!< the law's own geometry (sphere or disk)
    twoD        //!< force per unit depth on a disk: corr::evaluateOnDisk
};

struct EvalOptions
{
    Dimension dimension = Dimension::native;
    corr::DiskOptions disk;     //!< only used for 3D laws in 2D
};

//- The result columns, in output order
inline const char* const resultColumns[] = {"geometry", "Re", "Cd", "CdEff", "K", "force"};

//- One evaluation; validates s (corr::InvalidInput names the quantity)
inline corr::DragResult evaluate
(
    const corr::DragLaw& law,
    const corr::FlowState& s,
    const EvalOptions& opt
)
{
    return opt.dimension == Dimension::twoD
      ? corr::evaluateOnDisk(law, s, opt.disk)
      : law(s);
}

inline const char* KUnit(corr::Geometry g)
{
    return g == corr::Geometry::sphere ? "N s/m" : "N s/m2";
}

inline const char* forceUnit(corr::Geometry g)
{
    return g == corr::Geometry::sphere ? "N" : "N/m";
}

//- %.10g; NaN as nanText ("none" for a law without Cd in text output)
inline std::string formatNumber(double v, const char* nanText = "nan")
{
    if (std::isnan(v))
    {
        return nanText;
    }
    if (std::isinf(v))
    {
        return v > 0 ? "inf" : "-inf";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

//- The result cells geometry,Re,Cd,CdEff,K,force as CSV text
inline std::string resultCsvCells(const corr::DragResult& r, const corr::FlowState& s)
{
    return std::string(corr::name(r.geometry))
      + "," + formatNumber(r.Re)
      + "," + formatNumber(r.Cd)
      + "," + formatNumber(corr::effectiveCd(r, s))
      + "," + formatNumber(r.K)
      + "," + formatNumber(r.force);
}



} // namespace dragCalc
