/*---------------------------------------------------------------------------*\
    commands.hpp -- dragCalc: the options and entry points of the four
    subcommands (C++17, framework-free)

Description
    runList()    listCommand.cpp     every law, its geometry and coefficients
    runPoint()   pointCommand.cpp    one state -> Re, Cd, CdEff, K, force
    runCsv()     csvCommand.cpp      the same for every row of a CSV file
    runTable1()  table1Command.cpp   every law on the seed paper's Table 1
    Each returns the exit code and throws UsageError or InputError
    (cliInput.hpp); main (dragCalc.cpp) declares the options and catches.
\*---------------------------------------------------------------------------*/
#pragma once

#include "lawOptions.hpp"

#include <cstdlib>
#include <string>
#include <vector>

namespace dragCalc
{

struct PointOptions
{
    LawOptions law;
    double alphaF = 0, d = 0, u = 0, rho = 0, mu = 0;
    std::string velocity;
    std::string format = "text";
};

struct CsvOptions
{
    LawOptions law;
    std::string input;
    std::string output;
};

struct Table1Options
{
    // The repository's copy, found from anywhere once etc/bashrc is sourced
    std::string input =
        std::getenv("CFDDEM2D_DIR")
      ? std::string(std::getenv("CFDDEM2D_DIR")) + "/validation/seedTable1/table1.csv"
      : std::string("validation/seedTable1/table1.csv");
    std::string csv;
    double factor = 0.85;
    std::vector<std::string> models;
};

int runList();
int runPoint(const PointOptions& o);
int runCsv(const CsvOptions& o);
int runTable1(const Table1Options& o);

} // namespace dragCalc
