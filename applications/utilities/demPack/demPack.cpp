/*---------------------------------------------------------------------------*\
Application
    demPack

Description
    Writes a 2D disk packing as CSV (header "x,y,d", metres) for the LBM
    solver, made by the dem library: isotropic compaction by radius growth
    (default) or gravity deposition, deterministic for a seed.  Give two of
    --count, --diameter and --porosity; porosity is on the hydrodynamic
    diameter d_h = f d with --hydro-factor f (the seed paper uses 0.85).

    --seed-table1 DIR writes the seed paper's Table 1 packings (8 x 2 cm,
    periodic in y, walls at x = 0 and 0.08 m): 332, 215, 144, 70 disks of
    2 mm, 570 of 1 mm, 63 of 3 mm, 35 of 4 mm.

    Exit status: 0 success; 1 invalid input (also a request beyond int disks
    or the machine's memory, refused before allocating); 2 target
    unreachable (also a stage that did not converge within its limit).
    Long stages write a progress line on stderr every 5 s (--quiet: none;
    --progress-interval: another interval).

Usage
    demPack --count 332 --diameter 2e-3 --hydro-factor 0.85 -o pack.csv
    demPack --porosity 0.7 --diameter 2e-3 --hydro-factor 0.85 -o p.csv
    demPack --seed-table1 packings/
\*---------------------------------------------------------------------------*/

#include "packing/Packing.hpp"

#include "csvReader.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace
{

void report(const dem::Packing& p, double seconds, const std::string& file)
{
    std::printf
    (
        "%-40s N = %4zu  d = %.4g m  porosity = %.5f  hydrodynamic porosity"
        " (d_h = %.3g d) = %.5f  max overlap = %.2e d  %s %ld steps"
        "  %.2f s\n",
        file.c_str(), p.x.size(), p.d.empty() ? 0.0 : p.d[0], p.porosity,
        p.hydroFactor, p.hydroPorosity, p.maxOverlap, p.method.c_str(),
        p.steps, seconds
    );
}

dem::Packing timedPacking(const dem::PackingRequest& r, double& seconds)
{
    const auto t0 = std::chrono::steady_clock::now();
    dem::Packing p = dem::makePacking(r);
    seconds = std::chrono::duration<double>
        (std::chrono::steady_clock::now() - t0).count();
    return p;
}

//- Refuses (naming the options) a request beyond the machine's memory,
//  before anything is allocated
void refuseBeyondMemory(const dem::PackingRequest& r)
{
    const dem::PackingRequest resolved = dem::resolveRequest(r);
    const std::string shortfall = dem::memoryShortfall(resolved);
    if (shortfall.empty()) return;
    std::ostringstream os;
    if (r.count > 0)
    {
        os << "--count " << r.count;
    }
    else
    {
        os << "--porosity " << r.targetPorosity << " with --diameter "
           << r.diameter << " m (" << resolved.count << " disks)";
    }
    os << " " << shortfall << "; ask for fewer disks";
    throw dem::InputError(os.str());
}

//- Packs between walls set in by endGap from x = 0 and x = length (so that
//  an LBM pressure inlet/outlet keeps fluid cells in front of every disk),
//  then reports the porosities over the whole length x height domain
dem::Packing packWithEndGap
(
    dem::PackingRequest r, double length, double height, double endGap,
    double& seconds
)
{
    const bool gap = endGap > 0.0 && !r.box.periodicX;
    if (gap && 2.0*endGap >= length)
    {
        std::ostringstream os;
        os << "--end-gap " << endGap << " m leaves no room: it must be below"
           << " half the box length (--length " << length << " m)";
        throw dem::InputError(os.str());
    }
    if (gap)
    {
        r.box.lo = dem::Vec2(endGap, r.box.lo.y());
        r.box.hi = dem::Vec2(length - endGap, r.box.hi.y());
    }
    refuseBeyondMemory(r);
    dem::Packing p = timedPacking(r, seconds);
    if (gap)
    {
        double a = 0.0;
        for (double di : p.d) a += 0.25*M_PI*di*di;
        const double A = length*height;
        p.porosity = 1.0 - a/A;
        p.hydroPorosity = 1.0 - a*p.hydroFactor*p.hydroFactor/A;
    }
    return p;
}

//- Everything the command line sets
struct Options
{
    dem::PackingRequest r;
    std::string method = "compaction", periodic = "y", output, table1Dir;
    double length = 0.08, height = 0.02;
    bool verbose = false, quiet = false;
    double endGap = -1.0;   // < 0: default (0, or 3e-4 m for --seed-table1)
};

//- A number check whose message shows the bound as written (CLI11's
//  PositiveNumber prints the largest double in full)
CLI::Validator numberAbove(double lo, bool orEqual)
{
    return CLI::Validator
    (
        [lo, orEqual](std::string& s)
        {
            const auto v = io::parseNumber(s);
            if (v && (orEqual ? *v >= lo : *v > lo)) return std::string();
            std::ostringstream os;
            os << "'" << s << "' must be a finite number "
               << (orEqual ? ">= " : "> ") << lo;
            return os.str();
        },
        orEqual ? "NONNEGATIVE" : "POSITIVE"
    );
}

void addOptions(CLI::App& app, Options& o)
{
    dem::PackingRequest& r = o.r;
    const CLI::Validator positive = numberAbove(0.0, false);
    const CLI::Validator nonNegative = numberAbove(0.0, true);
    app.add_option("--method", o.method, "compaction | deposition")
        ->check(CLI::IsMember({"compaction", "deposition"}))
        ->capture_default_str();
    app.add_option("--length", o.length, "box length in x [m]")
        ->check(positive)->capture_default_str();
    app.add_option("--height", o.height, "box height in y [m]")
        ->check(positive)->capture_default_str();
    app.add_option("--periodic", o.periodic,
        "periodic directions: none | x | y | xy (others have walls)")
        ->check(CLI::IsMember({"none", "x", "y", "xy"}))
        ->capture_default_str();
    app.add_option("-n,--count", r.count, "number of disks")
        ->check(positive);
    app.add_option("-d,--diameter", r.diameter, "disk diameter [m]")
        ->check(positive);
    app.add_option("-p,--porosity", r.targetPorosity,
        "target porosity (on d_h = f d)")->check(CLI::Range(0.0, 0.999999));
    app.add_option("-f,--hydro-factor", r.hydroFactor,
        "hydrodynamic diameter factor f, d_h = f d (seed paper: 0.85)")
        ->check(CLI::Range(1e-6, 1.0))->capture_default_str();
    app.add_option("--spread", r.diameterSpread,
        "relative uniform diameter spread (0 = monodisperse)")
        ->check(CLI::Range(0.0, 0.99))->capture_default_str();
    app.add_option("-s,--seed", r.seed, "random seed")->capture_default_str();
    app.add_option("--overlap-tolerance", r.overlapTolerance,
        "largest overlap accepted, relative to d")
        ->check(positive)->capture_default_str();
    app.add_option("--friction", r.friction, "deposition: friction")
        ->check(nonNegative)->capture_default_str();
    app.add_option("--rolling-friction", r.rollingFriction,
        "deposition: rolling friction (without it disks on the floor roll"
        " for ever)")->check(nonNegative)->capture_default_str();
    app.add_option("-o,--output", o.output, "output CSV file");
    app.add_option("--seed-table1", o.table1Dir,
        "write the seed paper's seven Table 1 packings into this folder");
    app.add_option("--end-gap", o.endGap,
        "with walls in x: keep disks this far from x = 0 and x = length [m]"
        " (default 0; 3e-4 = 3 LBM cells of 0.1 mm for --seed-table1, so"
        " that lbmImb2D's pressure inlet/outlet accept the packing);"
        " porosity is still reported over the whole box")
        ->check(nonNegative);
    app.add_flag("-v,--verbose", o.verbose, "messages at each stage");
    app.add_flag("-q,--quiet", o.quiet,
        "no progress lines (otherwise one every --progress-interval seconds"
        " of a long stage, on stderr)");
    app.add_option("--progress-interval", r.progressInterval,
        "seconds between progress lines")
        ->check(nonNegative)->capture_default_str();
}

//- The seed paper's seven Table 1 packings into o.table1Dir
int writeSeedTable1(const Options& o)
{
    std::filesystem::create_directories(o.table1Dir);
    struct Row { int n; double d; };
    const Row rows[] = {{332, 2e-3}, {215, 2e-3}, {144, 2e-3},
        {70, 2e-3}, {570, 1e-3}, {63, 3e-3}, {35, 4e-3}};
    double total = 0.0, total2mm = 0.0;
    for (const Row& row : rows)
    {
        dem::PackingRequest q = o.r;
        q.box.lo = dem::Vec2(0.0, 0.0);
        q.box.hi = dem::Vec2(0.08, 0.02);
        q.box.periodicX = false;
        q.box.periodicY = true;
        q.count = row.n;
        q.diameter = row.d;
        q.targetPorosity = -1.0;
        q.hydroFactor = 0.85;
        double sec;
        const dem::Packing p = packWithEndGap
        (
            q, 0.08, 0.02, o.endGap < 0.0 ? 3e-4 : o.endGap, sec
        );
        const std::string file = o.table1Dir + "/table1_d"
            + std::to_string(int(std::lround(row.d*1e3))) + "mm_N"
            + std::to_string(row.n) + ".csv";
        dem::writeCsv(file, p);
        report(p, sec, file);
        total += sec;
        if (row.d == 2e-3) total2mm += sec;
    }
    std::printf("wall time: %.2f s for the four d = 2 mm packings, "
        "%.2f s for all seven\n", total2mm, total);
    return 0;
}

//- One packing as the options ask, into o.output
int writePacking(Options& o)
{
    if (o.output.empty())
    {
        std::cerr << "demPack: --output is required (or --seed-table1)\n";
        return 1;
    }
    dem::PackingRequest& r = o.r;
    r.method = o.method == "compaction"
        ? dem::PackingRequest::Method::compaction
        : dem::PackingRequest::Method::deposition;
    r.box.lo = dem::Vec2(0.0, 0.0);
    r.box.hi = dem::Vec2(o.length, o.height);
    r.box.periodicX = o.periodic == "x" || o.periodic == "xy";
    r.box.periodicY = o.periodic == "y" || o.periodic == "xy";
    double sec;
    const dem::Packing p =
        packWithEndGap(r, o.length, o.height, std::max(o.endGap, 0.0), sec);
    dem::writeCsv(o.output, p);
    report(p, sec, o.output);
    if (r.targetPorosity >= 0.0)
    {
        const double err =
            std::abs(p.hydroPorosity - r.targetPorosity)/r.targetPorosity;
        if (err > 0.005)
        {
            std::printf("note: porosity %.5f differs from the target "
                "%.5f by %.2f %% (the count is an integer; give --count "
                "and --porosity to solve the diameter exactly)\n",
                p.hydroPorosity, r.targetPorosity, 100.0*err);
        }
    }
    return 0;
}

} // namespace


int main(int argc, char** argv)
{
    CLI::App app
    {
        "demPack: deterministic 2D disk packings (CSV x,y,d) for the LBM "
        "solver"
    };
    Options o;
    addOptions(app, o);
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        if (e.get_exit_code() == 0)
        {
            return app.exit(e);     // --help
        }
        // documented exit status 1 (invalid input), not CLI11's own codes
        std::cerr << "demPack: " << e.what() << "\nRun with --help for the "
                     "options.\n";
        return 1;
    }

    if (o.verbose)
    {
        o.r.log = [](const std::string& s) { std::cerr << s << '\n'; };
    }
    if (!o.quiet)
    {
        o.r.progress = [](const std::string& s)
        {
            std::cerr << "demPack: " << s << std::endl;
        };
    }
    try
    {
        return o.table1Dir.empty() ? writePacking(o) : writeSeedTable1(o);
    }
    catch (const dem::UnreachableTarget& e)
    {
        std::cerr << "demPack: " << e.what() << '\n';
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "demPack: " << e.what() << '\n';
        return 1;
    }
}
