/*---------------------------------------------------------------------------*\
    dragCalc.cpp -- command-line calculator for the drag laws of
    src/correlations (framework-free, C++17, CLI11)

Description
    dragCalc list                      every law, its geometry and coefficients
    dragCalc point -m NAME ...         one state -> Re, Cd, CdEff, K, force
    dragCalc csv -m NAME -i IN -o OUT  the same for every row of a CSV file
    dragCalc table1 [-i table1.csv]    every law on the seed paper's Table 1

    Exit codes: 0 success; 1 bad input data or I/O error; 2 usage error
    (bad option, unknown model or coefficient).  See README.md.

    This file is the command line: the subcommands' options and the
    mapping of errors to exit codes; each subcommand is in its own file
    (commands.hpp).
\*---------------------------------------------------------------------------*/

#include "cliInput.hpp"
#include "commands.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

using namespace dragCalc;

namespace
{

CLI::App* addPointCommand(CLI::App& app, PointOptions& po)
{
    CLI::App* point = app.add_subcommand("point", "one state -> geometry, Re, Cd, CdEff, K, force");
    addLawOptions(point, po.law);
    point->add_option("--alphaF", po.alphaF, "fluid volume fraction (porosity), (0, 1]")
        ->required();
    point->add_option("--d", po.d, "particle diameter [m]")->required();
    point->add_option("--u", po.u, "slip speed |u_f - u_p| [m/s] (see --velocity)")->required();
    point->add_option
    (
        "--velocity", po.velocity, "kind of --u: interstitial or superficial (U = alphaF u)"
    )->required()->check(CLI::IsMember({"interstitial", "superficial"}));
    point->add_option("--rho", po.rho, "fluid density [kg/m3]")->required();
    point->add_option("--mu", po.mu, "dynamic viscosity [Pa s]")->required();
    point->add_option("--format", po.format, "text (readable) or csv (header + one row)")
        ->check(CLI::IsMember({"text", "csv"}))->capture_default_str();
    return point;
}

CLI::App* addCsvCommand(CLI::App& app, CsvOptions& co)
{
    CLI::App* csv = app.add_subcommand
    (
        "csv",
        "every row of a CSV file (columns alphaF d rho mu and u_interstitial or u_superficial;\n"
        "other columns are copied) -> the same columns + geometry,Re,Cd,CdEff,K,force"
    );
    addLawOptions(csv, co.law);
    csv->add_option("-i,--input", co.input, "input CSV file ('-' = stdin)")->required();
    csv->add_option
    (
        "-o,--output", co.output,
        "output CSV file ('-' = stdout); written atomically: left untouched on error"
    )->required();
    return csv;
}

CLI::App* addTable1Command(CLI::App& app, Table1Options& to)
{
    CLI::App* table1 = app.add_subcommand
    (
        "table1", "every law on the seed paper's Table 1 packings, against the paper's LBM drag"
    );
    table1->add_option("-i,--input", to.input, "Table 1 CSV (default: validation/seedTable1/table1.csv)")
        ->capture_default_str();
    table1->add_option("--hydrodynamic-factor", to.factor, "d_h/d used for porosity and the laws")
        ->check(CLI::Range(1e-3, 1.0))->capture_default_str();
    table1->add_option
    (
        "--csv", to.csv, "also write the table as CSV to this file ('-': CSV only, to stdout)"
    );
    table1->add_option("-m,--model", to.models, "only these laws (repeatable; default: all)");
    return table1;
}

void printUsageError(const char* what)
{
    std::fprintf
    (
        stderr, "dragCalc: error: %s\nRun with --help for more information.\n", what
    );
}

} // namespace


int main(int argc, char** argv)
{
    CLI::App app
    {
        "dragCalc: evaluate the drag laws of src/correlations (F = K (u_f - u_p) on one\n"
        "particle; sphere laws in N, disk laws in N per metre of depth)"
    };
    app.require_subcommand(1);
    app.footer
    (
        "Exit codes:\n"
        "  0  success\n"
        "  1  bad input data (missing CSV column, non-numeric cell, empty file,\n"
        "     physically invalid value) or I/O error; CSV errors are reported as\n"
        "     'dragCalc: error: <file>:<line>: ...'\n"
        "  2  usage error: bad option, unknown model or coefficient\n"
        "Run 'dragCalc <subcommand> --help' for the options of a subcommand."
    );
    CLI::App* list = app.add_subcommand("list", "every law: geometry, summary, coefficients");
    PointOptions po;
    CLI::App* point = addPointCommand(app, po);
    CsvOptions co;
    CLI::App* csv = addCsvCommand(app, co);
    Table1Options to;
    CLI::App* table1 = addTable1Command(app, to);
    for (CLI::App* sub : {list, point, csv, table1})
    {
        sub->footer("Exit codes: 0 success; 1 bad input data or I/O error; 2 usage error\n");
    }

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        // --help and friends are not errors; the rest get the one prefix
        // scripts can rely on
        if (e.get_exit_code() == 0)
        {
            return app.exit(e);
        }
        printUsageError(e.what());
        return exitUsage;
    }

    try
    {
        if (list->parsed()) return runList();
        if (point->parsed()) return runPoint(po);
        if (csv->parsed()) return runCsv(co);
        if (table1->parsed()) return runTable1(to);
    }
    catch (const UsageError& e)
    {
        printUsageError(e.what());
        return exitUsage;
    }
    catch (const InputError& e)
    {
        std::fprintf(stderr, "dragCalc: error: %s\n", e.what());
        return exitBadInput;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "dragCalc: error: %s\n", e.what());
        return exitBadInput;
    }
    return exitUsage;
}
