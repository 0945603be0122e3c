/*---------------------------------------------------------------------------*\
    dragFit.cpp -- fits the 2D power-law drag C_D = a eps^b Re^c to resolved
    drag data, and writes a powerLawCoeffs dictionary the drag library reads
    (framework-free, C++17, CLI11, Eigen)

Usage
    dragFit table1 [-i table1.csv] [--diameter d|dh] [-o powerLawCoeffs]
    dragFit csv -i data.csv [-o powerLawCoeffs]
        data.csv columns: alphaF, d, rho, mu, force (drag per unit depth on
        one disk [N/m]) and one of u_interstitial, u_superficial [m/s]

    Both fits are printed: c free, and c fixed (--fix-c, default -1, the
    seed paper's choice), beside the seed paper's Eq. 23 (a = 28.2087,
    b = -7.25, c = -1, R^2 = 0.960).  -o writes the fit chosen by --write
    (fixed: default, or free) as an OpenFOAM dictionary:
        powerLawCoeffs { a ...; b ...; c ...; }
    to be #include'd in a drag dictionary with 'type powerLaw;'.

    Exit codes: 0 success; 1 bad input data or I/O error; 2 usage error.
\*---------------------------------------------------------------------------*/

#include "fitInput.hpp"
#include "powerLawFit.hpp"

#include "atomicOutput.hpp"
#include "csvReader.hpp"
#include "seedTable1.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace dragFit;

namespace
{

// The seed paper's Eq. 23 and its reported R^2
constexpr double seedA = 28.2087, seedB = -7.25, seedC = -1.0, seedR2 = 0.960;

void printFit(const char* title, const PowerLawFit& f)
{
    std::printf("%s (n = %zu, %zu degrees of freedom)\n", title, f.n, f.dof);
    auto line = [](const char* name, const Estimate& e)
    {
        if (e.fixed)
        {
            std::printf("  %s = %-10.6g (fixed)\n", name, e.value);
        }
        else
        {
            std::printf
            (
                "  %s = %-10.6g 95%% CI [%.6g, %.6g]   std. error %.3g%s\n",
                name, e.value, e.ciLow, e.ciHigh, e.stdError,
                name[0] == 'a' ? " (of ln a)" : ""
            );
        }
    };
    line("a", f.a);
    line("b", f.b);
    line("c", f.c);
    std::printf
    (
        "  R^2 of ln C_D = %.4f, R^2 of C_D = %.4f, rms residual of ln C_D = %.4f\n",
        f.r2Log, f.r2Linear, f.rmsLog
    );
}

std::string coeffsDictionary(const PowerLawFit& f, const std::string& source)
{
    std::ostringstream os;
    os.precision(10);
    os  << "// powerLawCoeffs written by dragFit from " << source << "\n"
        << "// C_D = a eps^b Re^c, Re = rho u d/mu, u interstitial (2D disks)\n"
        << "// c " << (f.c.fixed ? "fixed" : "fitted") << "; n = " << f.n
        << ", R^2 of ln C_D = " << f.r2Log << ", R^2 of C_D = " << f.r2Linear << "\n"
        << "// use: drag { type powerLaw; #include \"powerLawCoeffs\" }\n"
        << "powerLawCoeffs\n{\n"
        << "    a               " << f.a.value << ";\n"
        << "    b               " << f.b.value << ";\n"
        << "    c               " << f.c.value << ";\n"
        << "}\n";
    return os.str();
}

//- The options of both subcommands
struct FitOptions
{
    std::string input, output, diameter = "d", write = "fixed";
    double fixC = -1.0;
};

//- Declares the subcommands table1 and csv; returns table1
CLI::App* addSubcommands(CLI::App& app, FitOptions& o)
{
    const char* env = std::getenv("CFDDEM2D_DIR");
    std::string table1Default =
        env ? std::string(env) + "/validation/seedTable1/table1.csv"
            : std::string("validation/seedTable1/table1.csv");

    CLI::App* table1 = app.add_subcommand
    (
        "table1", "fit the seed paper's Table 1 (LBM drag per particle)"
    );
    table1->add_option("-i,--input", o.input, "Table 1 CSV")->default_val(table1Default);
    table1->add_option
    (
        "--diameter", o.diameter,
        "diameter in C_D and Re: d (the paper's d_p) or dh (0.85 d)"
    )->check(CLI::IsMember({"d", "dh"}))->capture_default_str();

    CLI::App* csv = app.add_subcommand
    (
        "csv", "fit a CSV of resolved data (alphaF d rho mu force, u_interstitial or u_superficial)"
    );
    csv->add_option("-i,--input", o.input, "data CSV")->required();

    // nan and inf would give a dictionary of NaNs
    const CLI::Validator finiteNumber
    (
        [](std::string& s)
        {
            return io::parseNumber(s) ? std::string()
                : "'" + s + "' is not a finite number";
        },
        "FINITE"
    );
    for (CLI::App* sub : {table1, csv})
    {
        sub->add_option("--fix-c", o.fixC, "value of c in the fixed-c fit")
            ->check(finiteNumber)->capture_default_str();
        sub->add_option("-o,--output", o.output, "write powerLawCoeffs here ('-': stdout)");
        sub->add_option("--write", o.write, "which fit -o writes")
            ->check(CLI::IsMember({"fixed", "free"}))->capture_default_str();
    }
    return table1;
}

//- The seed's law on the same points, for a like-for-like R^2
void printSeedOnPoints(const std::vector<FitPoint>& pts)
{
    double ssrLog = 0, sstLog = 0, mean = 0;
    for (const FitPoint& q : pts) mean += std::log(q.Cd)/pts.size();
    for (const FitPoint& q : pts)
    {
        const double r = std::log(q.Cd) - std::log(powerLawCd(seedA, seedB, seedC, q.alphaF, q.Re));
        ssrLog += r*r;
        sstLog += (std::log(q.Cd) - mean)*(std::log(q.Cd) - mean);
    }
    std::printf("  on these points its R^2 of ln C_D = %.4f\n", 1 - ssrLog/sstLog);
}

//- Writes the fit chosen by --write to --output (InputError if c < -1)
void writeChosenFit
(
    const FitOptions& o, const PowerLawFit& freeFit, const PowerLawFit& fixedFit
)
{
    const PowerLawFit& chosen = o.write == "free" ? freeFit : fixedFit;
    if (chosen.c.value < -1.0)
    {
        throw InputError
        (
            "the " + o.write + " fit has c = " + std::to_string(chosen.c.value)
          + " < -1, which the drag library rejects (K unbounded at zero slip);"
            " write the fixed-c fit instead (--write fixed)"
        );
    }
    io::AtomicOutput out(o.output);
    out.write(coeffsDictionary(chosen, o.input));
    out.commit();
    if (o.output != "-")
    {
        std::printf("\nWrote the %s fit to %s\n", o.write.c_str(), o.output.c_str());
    }
}

//- Both fits of the points, printed beside the seed paper's; -o written
void runFit(const FitOptions& o, bool table1)
{
    const std::vector<FitPoint> pts =
        table1 ? table1Points(o.input, o.diameter) : csvPoints(o.input);

    const PowerLawFit freeFit = fitPowerLaw(pts);
    const PowerLawFit fixedFit = fitPowerLaw(pts, o.fixC);

    std::printf("dragFit: C_D = a eps^b Re^c on %zu points of %s\n\n", pts.size(), o.input.c_str());
    printFit("c free", freeFit);
    std::printf("\n");
    char title[64];
    std::snprintf(title, sizeof title, "c fixed at %g", o.fixC);
    printFit(title, fixedFit);
    std::printf
    (
        "\nSeed paper, Eq. 23: a = %g, b = %g, c = %g, R^2 = %.3f (its R^2 definition is not stated)\n",
        seedA, seedB, seedC, seedR2
    );
    if (table1)
    {
        printSeedOnPoints(pts);
    }
    if (!o.output.empty())
    {
        writeChosenFit(o, freeFit, fixedFit);
    }
}

} // End anonymous namespace


int main(int argc, char** argv)
{
    CLI::App app
    {
        "dragFit: least-squares fit of C_D = a eps^b Re^c (log space) to resolved drag\n"
        "data; writes a powerLawCoeffs dictionary for the drag library"
    };
    app.require_subcommand(1);
    app.footer("Exit codes: 0 success; 1 bad input data or I/O error; 2 usage error");
    FitOptions o;
    CLI::App* table1 = addSubcommands(app, o);

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        if (e.get_exit_code() == 0)
        {
            return app.exit(e);
        }
        std::fprintf(stderr, "dragFit: error: %s\nRun with --help for more information.\n", e.what());
        return 2;
    }

    try
    {
        runFit(o, table1->parsed());
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "dragFit: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
