/*---------------------------------------------------------------------------*\
    table1Report.hpp -- dragCalc table1: the drag of every law on every
    Table 1 packing, and its two reports (C++17, framework-free)

Description
    Table1Results holds what runTable1 (table1Command.cpp) computes;
    table1Csv() writes it as CSV (table1Command.cpp), printTable1() as the
    printed tables and summary (table1Print.cpp).
\*---------------------------------------------------------------------------*/
#pragma once

#include "table1.hpp"

#include <string>
#include <vector>

namespace dragCalc
{

struct Table1Results
{
    std::vector<Table1Law> laws;
    //- laws not shown (no default coefficients, or 'none')
    std::vector<std::string> skipped;
    std::vector<Table1Row> rows;
    //- flow state of each row
    std::vector<corr::FlowState> states;
    //- drag[law][row] [N/m]
    std::vector<std::vector<double>> drag;
    Table1Setup setup;
};

//- Samples whose empirical columns the paper got wrong (see reference README)
inline bool paperInconsistent(int sample)
{
    return sample == 20;
}

//- The results as CSV: one line a row, two or four columns a law
std::string table1Csv(const Table1Results& t);

//- The printed tables (2D laws and the paper check, then 3D laws four at
//  a time) and the summary; input is the Table 1 file named in the title
void printTable1(const Table1Results& t, const std::string& input);

} // namespace dragCalc
