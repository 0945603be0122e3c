/*---------------------------------------------------------------------------*\
    lawOptions.hpp -- dragCalc: the drag-law options shared by 'point' and
    'csv' (C++17, framework-free, CLI11)

Description
    addLawOptions() declares -m, -c, --dimension, --porosity-mapping and
    --disk-force on a subcommand; buildLaw() and evalOptions() turn the
    parsed values into the law and how it is evaluated (UsageError on a
    bad coefficient or option combination); evaluationText() says the
    latter in words.
\*---------------------------------------------------------------------------*/
#pragma once

#include "dragCalcCore.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace dragCalc
{

//- Options shared by point and csv
struct LawOptions
{
    std::string model;
    std::vector<std::string> coeffs;
    std::string dimension = "native";
    std::string porosityMapping = "none";
    std::string diskForce = "perSolidVolume";
    CLI::Option* porosityMappingOpt = nullptr;
    CLI::Option* diskForceOpt = nullptr;
};

void addLawOptions(CLI::App* app, LawOptions& o);

corr::DragLaw buildLaw(const LawOptions& o);

EvalOptions evalOptions(const LawOptions& o);

//- How the law is evaluated, in words
std::string evaluationText(const corr::DragLaw& law, const EvalOptions& e);

} // namespace dragCalc
