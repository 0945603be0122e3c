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
\*---------------------------------------------------------------------------*/

#include "csvReader.hpp"
#include "dragCalcCore.hpp"
#include "table1.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace dragCalc;
using namespace io;
using namespace seed;

namespace
{

//- Usage error (exit 2), input-data error (exit 1)
struct UsageError : std::runtime_error { using std::runtime_error::runtime_error; };
struct InputError : std::runtime_error { using std::runtime_error::runtime_error; };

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

void addLawOptions(CLI::App* app, LawOptions& o)
{
    app->add_option("-m,--model", o.model, "drag law (see 'dragCalc list')")->required();
    app->add_option
    (
        "-c,--coeff", o.coeffs,
        "coefficient key=value of the law (repeatable), e.g. -c n=2.65"
    );
    app->add_option
    (
        "--dimension", o.dimension,
        "native: the law's own geometry (sphere or disk); 2D: force per unit depth "
        "on a disk (corr::evaluateOnDisk)"
    )->check(CLI::IsMember({"native", "2D"}))->capture_default_str();
    o.porosityMappingOpt = app->add_option
    (
        "--porosity-mapping", o.porosityMapping,
        "3D law in 2D: porosity the law sees (needs --dimension 2D)"
    )->check(CLI::IsMember({"none", "Hoomans"}))->capture_default_str();
    o.diskForceOpt = app->add_option
    (
        "--disk-force", o.diskForce,
        "3D law in 2D: sphere -> disk force conversion (needs --dimension 2D)"
    )->check(CLI::IsMember({"perSolidVolume", "perMixtureVolume", "sphereAsDisk"}))
     ->capture_default_str();
}

corr::DragLaw buildLaw(const LawOptions& o)
{
    corr::CoeffValues given;
    for (const auto& kv : o.coeffs)
    {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
        {
            throw UsageError("-c '" + kv + "': expected key=value");
        }
        const std::string key = kv.substr(0, eq);
        if (given.count(key))
        {
            throw UsageError("-c: coefficient '" + key + "' given twice");
        }
        given[key] = kv.substr(eq + 1);
    }
    try
    {
        return corr::makeDragLaw(o.model, given);
    }
    catch (const std::invalid_argument& e)
    {
        throw UsageError(e.what());
    }
}

EvalOptions evalOptions(const LawOptions& o)
{
    EvalOptions e;
    e.dimension = o.dimension == "2D" ? Dimension::twoD : Dimension::native;
    if (e.dimension == Dimension::native)
    {
        for (const CLI::Option* opt : {o.porosityMappingOpt, o.diskForceOpt})
        {
            if (opt->count() > 0)
            {
                throw UsageError(opt->get_name() + " only applies with --dimension 2D");
            }
        }
    }
    e.disk.porosityMapping = corr::porosityMappingFromName(o.porosityMapping);
    e.disk.diskForce = corr::diskForceFromName(o.diskForce);
    return e;
}

//- How the law is evaluated, in words
std::string evaluationText(const corr::DragLaw& law, const EvalOptions& e)
{
    std::string s = std::string(law.geometry() == corr::Geometry::sphere ? "3D" : "2D")
      + " law";
    if (e.dimension == Dimension::native || law.geometry() == corr::Geometry::disk)
    {
        return s + ", native geometry";
    }
    return s + " on a 2D disk: porosity mapping " + corr::name(e.disk.porosityMapping)
      + ", disk force " + corr::name(e.disk.diskForce);
}

std::string readFile(const std::string& path)
{
    std::ostringstream ss;
    if (path == "-")
    {
        ss << std::cin.rdbuf();
        return ss.str();
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw InputError(path + ": cannot open for reading");
    }
    ss << in.rdbuf();
    if (in.bad())
    {
        throw InputError(path + ": read error");
    }
    return ss.str();
}

std::string displayName(const std::string& path)
{
    return path == "-" ? "<stdin>" : path;
}

//- "file:line: message"
InputError atLine(const std::string& file, std::size_t line, const std::string& msg)
{
    return InputError(displayName(file) + ":" + std::to_string(line) + ": " + msg);
}


// * * * * * * * * * * * * * * * * * list  * * * * * * * * * * * * * * * * * //

int runList()
{
    std::printf("%-16s %-8s %s\n", "name", "geometry", "summary / coefficients (default)");
    for (const auto& spec : corr::dragLawSpecs())
    {
        std::printf("%-16s %-8s %s\n", spec.name.c_str(), corr::name(spec.geometry),
                    spec.summary.c_str());
        if (spec.coeffs.empty())
        {
            std::printf("%26s(no coefficients)\n", "");
        }
        for (const auto& c : spec.coeffs)
        {
            const std::string def = c.defaultValue.empty() ? "required" : c.defaultValue;
            std::printf("%26s%-20s %-9s %s\n", "", c.name.c_str(), def.c_str(),
                        c.description.c_str());
        }
    }
    std::printf
    (
        "\nsphere: K [N s/m], force [N] on one sphere; disk: K [N s/m2], force [N/m]"
        " per unit depth on one disk.\nw = |u_f - u_p| is the interstitial slip, eps the"
        " porosity, eps w the superficial slip.\nSet coefficients with -c key=value.\n"
    );
    return exitOk;
}


// * * * * * * * * * * * * * * * * * point * * * * * * * * * * * * * * * * * //

struct PointOptions
{
    LawOptions law;
    double alphaF = 0, d = 0, u = 0, rho = 0, mu = 0;
    std::string velocity;
    std::string format = "text";
};

int runPoint(const PointOptions& o)
{
    const corr::DragLaw law = buildLaw(o.law);
    const EvalOptions e = evalOptions(o.law);
    const double w =
        o.velocity == "superficial" ? corr::superficialToInterstitial(o.u, o.alphaF) : o.u;
    const corr::FlowState s{o.alphaF, w, o.d, o.rho, o.mu};
    corr::DragResult r;
    try
    {
        r = evaluate(law, s, e);
    }
    catch (const corr::InvalidInput& ex)
    {
        throw InputError(ex.what());
    }

    if (o.format == "csv")
    {
        std::printf
        (
            "alphaF,d,u_interstitial,rho,mu,geometry,Re,Cd,CdEff,K,force\n%s,%s,%s,%s,%s,%s\n",
            formatNumber(o.alphaF).c_str(), formatNumber(o.d).c_str(),
            formatNumber(w).c_str(), formatNumber(o.rho).c_str(),
            formatNumber(o.mu).c_str(), resultCsvCells(r, s).c_str()
        );
        return exitOk;
    }
    std::printf("law       %s (%s)\n", law.name().c_str(), evaluationText(law, e).c_str());
    std::printf
    (
        "input     alphaF %s, d %s m, u %s m/s interstitial (U %s m/s superficial),"
        " rho %s kg/m3, mu %s Pa s\n",
        formatNumber(o.alphaF).c_str(), formatNumber(o.d).c_str(), formatNumber(w).c_str(),
        formatNumber(corr::interstitialToSuperficial(w, o.alphaF)).c_str(),
        formatNumber(o.rho).c_str(), formatNumber(o.mu).c_str()
    );
    std::printf("geometry  %s\n", corr::name(r.geometry));
    std::printf("Re        %s\n", formatNumber(r.Re).c_str());
    std::printf("Cd        %s\n", formatNumber(r.Cd, "none").c_str());
    std::printf("CdEff     %s\n", formatNumber(corr::effectiveCd(r, s), "none").c_str());
    std::printf("K         %s %s\n", formatNumber(r.K).c_str(), KUnit(r.geometry));
    std::printf("force     %s %s\n", formatNumber(r.force).c_str(), forceUnit(r.geometry));
    return exitOk;
}


// * * * * * * * * * * * * * * * * * csv * * * * * * * * * * * * * * * * * * //

struct CsvOptions
{
    LawOptions law;
    std::string input;
    std::string output;
};

//- The input column a corr::validate message is about (by its wording)
std::string columnOfQuantity(const std::string& msg, const std::string& velocityColumn)
{
    const std::pair<const char*, std::string> map[] =
    {
        {"alphaF", "alphaF"}, {"slip speed", velocityColumn},
        {"particle diameter", "d"}, {"fluid density", "rho"}, {"dynamic viscosity", "mu"}
    };
    for (const auto& m : map)
    {
        if (msg.rfind(m.first, 0) == 0)
        {
            return m.second;
        }
    }
    return "";
}

int runCsv(const CsvOptions& o)
{
    const corr::DragLaw law = buildLaw(o.law);
    const EvalOptions e = evalOptions(o.law);

    const std::string text = readFile(o.input);
    CsvTable t;
    try
    {
        t = parseCsv(text);
    }
    catch (const CsvError& ex)
    {
        throw atLine(o.input, ex.line(), ex.what());
    }

    auto need = [&](const char* name)
    {
        const auto c = t.column(name);
        if (!c)
        {
            throw atLine
            (
                o.input, t.headerLine,
                std::string("missing column '") + name
              + "' (required: alphaF d rho mu and u_interstitial or u_superficial)"
            );
        }
        return *c;
    };
    const std::size_t cAlpha = need("alphaF");
    const std::size_t cD = need("d");
    const std::size_t cRho = need("rho");
    const std::size_t cMu = need("mu");
    const auto cUi = t.column("u_interstitial");
    const auto cUs = t.column("u_superficial");
    if (bool(cUi) == bool(cUs))
    {
        throw atLine
        (
            o.input, t.headerLine,
            cUi ? "both u_interstitial and u_superficial given; give exactly one"
                : "missing column 'u_interstitial' or 'u_superficial' (give exactly one)"
        );
    }
    const bool superficial = bool(cUs);
    const std::size_t cU = superficial ? *cUs : *cUi;
    for (const char* rc : resultColumns)
    {
        if (t.column(rc))
        {
            throw atLine
            (
                o.input, t.headerLine,
                std::string("input column '") + rc + "' clashes with an output column;"
                " rename or drop it"
            );
        }
    }

    // Every row is computed before anything is written
    std::string out;
    for (std::size_t k = 0; k < t.header.size(); ++k)
    {
        out += t.header[k] + ",";
    }
    out += "geometry,Re,Cd,CdEff,K,force\n";
    for (std::size_t k = 0; k < t.rows.size(); ++k)
    {
        const auto& cells = t.rows[k];
        const std::size_t line = t.rowLines[k];
        auto num = [&](std::size_t c)
        {
            try
            {
                return cellNumber(t, k, c);
            }
            catch (const CsvError& ex)
            {
                throw atLine(o.input, ex.line(), ex.what());
            }
        };
        const double alphaF = num(cAlpha);
        const double u = num(cU);
        const corr::FlowState s
        {
            alphaF, superficial ? corr::superficialToInterstitial(u, alphaF) : u,
            num(cD), num(cRho), num(cMu)
        };
        corr::DragResult r;
        try
        {
            r = evaluate(law, s, e);
        }
        catch (const corr::InvalidInput& ex)
        {
            std::string msg = ex.what();
            const std::string col = columnOfQuantity(msg, t.header[cU]);
            if (!col.empty())
            {
                msg += " (column '" + col + "' = '" + cells[*t.column(col)] + "')";
            }
            throw atLine(o.input, line, msg);
        }
        for (const auto& c : cells)
        {
            out += c + ",";
        }
        out += resultCsvCells(r, s) + "\n";
    }

    try
    {
        AtomicOutput f(o.output);
        f.write(out);
        f.commit();
    }
    catch (const std::runtime_error& ex)
    {
        throw InputError(ex.what());
    }
    return exitOk;
}


// * * * * * * * * * * * * * * * * table1  * * * * * * * * * * * * * * * * * //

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

//- Samples whose empirical columns the paper got wrong (see reference README)
bool paperInconsistent(int sample)
{
    return sample == 20;
}

//- A drag value in 7 characters, 4 significant digits kept with zeros
std::string dragText(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, v < 1e-3 || v >= 1e5 ? "%.1e" : "%#.4g", v);
    return buf;
}

//- A ratio in 7 characters: 3 decimals, or mantissa-exponent if small
std::string ratioText(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, v < 0.01 || v >= 1e3 ? "%.1e" : "%.3f", v);
    return buf;
}

int runTable1(const Table1Options& o)
{
    for (const auto& m : o.models)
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
    std::vector<std::string> skipped;
    const std::vector<Table1Law> laws = table1Laws(skipped, o.models);
    if (laws.empty())
    {
        throw UsageError("table1: none of the selected laws can run with default coefficients");
    }

    const std::string text = readFile(o.input);
    std::vector<Table1Row> rows;
    try
    {
        rows = readTable1(parseCsv(text));
    }
    catch (const CsvError& ex)
    {
        throw atLine(o.input, ex.line(), ex.what());
    }
    if (rows.empty())
    {
        throw atLine(o.input, 1, "no data rows");
    }
    if (rows.size() != 30)
    {
        std::fprintf
        (
            stderr, "dragCalc: warning: %s has %zu rows; the seed paper's Table 1 has 30\n",
            displayName(o.input).c_str(), rows.size()
        );
    }
    Table1Setup setup;
    setup.hydrodynamicFactor = o.factor;

    // drag[law][row] [N/m]
    std::vector<std::vector<double>> drag(laws.size(), std::vector<double>(rows.size()));
    std::vector<corr::FlowState> states;
    for (std::size_t j = 0; j < rows.size(); ++j)
    {
        states.push_back(table1State(rows[j], setup));
        for (std::size_t l = 0; l < laws.size(); ++l)
        {
            try
            {
                drag[l][j] = table1Drag(laws[l], rows[j], setup);
            }
            catch (const corr::InvalidInput& ex)
            {
                throw atLine(o.input, rows[j].line, ex.what());
            }
        }
    }

    // ---- CSV ('-': stdout, instead of the printed table)
    if (!o.csv.empty())
    {
        std::string out =
            "sample,porosity_label,d_m,d_h_m,N,eps,gradient,U_m_s,u_m_s,Re,lbm_drag_1e-2N";
        auto csvName = [](const Table1Law& l)
        {
            return l.paperCheck ? std::string("DiFelice_seedPaper") : l.label;
        };
        for (const auto& l : laws)
        {
            const std::string unit = l.paperCheck ? "1e-5N" : "1e-2N";
            out += "," + csvName(l) + "_drag_" + unit + "," + csvName(l) + "_ratio_lbm";
            if (l.paperCheck)
            {
                out += ",paper_difelice_drag_1e-5N," + csvName(l) + "_ratio_paper";
            }
        }
        out += "\n";
        for (std::size_t j = 0; j < rows.size(); ++j)
        {
            const Table1Row& r = rows[j];
            const corr::FlowState& s = states[j];
            out += std::to_string(r.sample) + "," + formatNumber(r.porosityLabel) + ","
              + formatNumber(r.d) + "," + formatNumber(s.d) + "," + std::to_string(r.N) + ","
              + formatNumber(s.alphaF) + "," + formatNumber(r.gradient) + ","
              + formatNumber(r.U) + "," + formatNumber(s.slip) + ","
              + formatNumber(corr::ReInterstitial(s)) + "," + formatNumber(r.lbmDrag*1e2);
            for (std::size_t l = 0; l < laws.size(); ++l)
            {
                out += "," + formatNumber(drag[l][j]/laws[l].unit)
                  + "," + formatNumber(drag[l][j]/r.lbmDrag);
                if (laws[l].paperCheck)
                {
                    out += "," + formatNumber(r.paperDiFeliceDrag/laws[l].unit)
                      + "," + formatNumber(drag[l][j]/r.paperDiFeliceDrag);
                }
            }
            out += "\n";
        }
        try
        {
            AtomicOutput f(o.csv);
            f.write(out);
            f.commit();
        }
        catch (const std::runtime_error& ex)
        {
            throw InputError(ex.what());
        }
    }
    if (o.csv == "-")
    {
        return exitOk;
    }

    // ---- printed table
    std::printf
    (
        "Seed paper Table 1: total drag per metre of depth on each fixed packing,\n"
        "every law of the library against the paper's LBM drag (%s).\n"
        "  packing  N disks in %g m x %g m, d_h = %g d, eps = 1 - N pi d_h^2/4 / (L H)\n"
        "  flow     U = paper's superficial velocity, u = U/eps, Re = rho u d_h/mu,"
        " rho %g kg/m3, mu %g Pa s\n"
        "  laws     2D laws natively; 3D laws on disks (evaluateOnDisk, d = d_h, porosity\n"
        "           mapping none, disk force perSolidVolume); drag = N x force per disk\n"
        "  DiFelice(paper) = DiFelice seedPaperEvaluation=true, disk force sphereAsDisk:\n"
        "           the paper's own (naive) evaluation, compared with its Di Felice column\n"
        "  drag in 1e-2 N (1e-5 N for DiFelice(paper)), ratio = law / LBM\n",
        displayName(o.input).c_str(), setup.length, setup.height, setup.hydrodynamicFactor,
        setup.rho, setup.mu
    );

    // Left columns: full in the first block, short in the 3D-law blocks
    const char* fullHead[2] =
    {
        "  #  d    N     eps      i        U    Re    LBM",
        "    mm                       1e-4m/s       1e-2N"
    };
    const char* shortHead[2] =
    {
        "  #  d     eps      i    LBM",
        "    mm                 1e-2N"
    };
    auto left = [&](std::size_t j, bool full, bool flag)
    {
        const Table1Row& r = rows[j];
        if (full)
        {
            std::printf
            (
                "%3d%c%2g %4d %6.4f %6g %8.2f %5.2g %6.2f", r.sample, flag ? '*' : ' ',
                r.d*1e3, r.N, states[j].alphaF, r.gradient, r.U*1e4,
                corr::ReInterstitial(states[j]), r.lbmDrag*1e2
            );
        }
        else
        {
            std::printf
            (
                "%3d%c%2g %6.4f %6g %6.2f", r.sample, flag ? '*' : ' ', r.d*1e3,
                states[j].alphaF, r.gradient, r.lbmDrag*1e2
            );
        }
    };

    // Blocks: 2D laws and the paper check first, then 3D laws four at a time
    std::vector<std::vector<std::size_t>> blocks(1);
    std::vector<std::size_t> threeD;
    for (std::size_t l = 0; l < laws.size(); ++l)
    {
        if (laws[l].law.geometry() == corr::Geometry::disk || laws[l].paperCheck)
        {
            blocks[0].push_back(l);
        }
        else
        {
            threeD.push_back(l);
        }
    }
    if (blocks[0].empty())
    {
        blocks.clear();
    }
    for (std::size_t k = 0; k < threeD.size(); k += 4)
    {
        blocks.emplace_back(threeD.begin() + k, threeD.begin() + std::min(k + 4, threeD.size()));
    }

    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
        const auto& block = blocks[b];
        const bool full = b == 0;
        const char* const* head = full ? fullHead : shortHead;
        std::string title = head[0];
        for (std::size_t l : block)
        {
            char buf[64];
            std::snprintf
            (
                buf, sizeof buf, laws[l].paperCheck ? " | %-27s" : " | %-16s",
                laws[l].label.c_str()
            );
            title += buf;
        }
        title.erase(title.find_last_not_of(' ') + 1);
        std::printf("\n%s\n%s", title.c_str(), head[1]);
        for (std::size_t l : block)
        {
            std::printf(laws[l].paperCheck ? " |  1e-5N   paper  /paper" : " |  1e-2N   ratio");
        }
        std::printf("\n");
        bool anyFlag = false;
        for (std::size_t j = 0; j < rows.size(); ++j)
        {
            bool flag = false;
            for (std::size_t l : block)
            {
                flag = flag || (laws[l].paperCheck && paperInconsistent(rows[j].sample));
            }
            anyFlag = anyFlag || flag;
            left(j, full, flag);
            for (std::size_t l : block)
            {
                const double v = drag[l][j]/laws[l].unit;
                if (laws[l].paperCheck)
                {
                    std::printf
                    (
                        " | %7.3f %7.2f %7s", v, rows[j].paperDiFeliceDrag/laws[l].unit,
                        ratioText(drag[l][j]/rows[j].paperDiFeliceDrag).c_str()
                    );
                }
                else
                {
                    std::printf
                    (
                        " | %7s %7s", dragText(v).c_str(),
                        ratioText(drag[l][j]/rows[j].lbmDrag).c_str()
                    );
                }
            }
            std::printf("\n");
        }
        if (anyFlag)
        {
            std::printf
            (
                "  * #20: the paper's empirical columns are inconsistent in this row (they fit\n"
                "    a gradient near 0.0005, not 0.004); its LBM value is consistent\n"
            );
        }
    }

    // ---- summary
    std::printf
    (
        "\nSummary: ratio law/LBM over the %zu rows (LBM is the reference)\n"
        "  %-16s %8s %8s %8s   %s\n",
        rows.size(), "law", "median", "min", "max", "rows of min, max"
    );
    std::vector<std::size_t> order;
    for (const auto& block : blocks)
    {
        order.insert(order.end(), block.begin(), block.end());
    }
    for (std::size_t l : order)
    {
        std::vector<double> ratio;
        std::size_t jMin = 0, jMax = 0;
        for (std::size_t j = 0; j < rows.size(); ++j)
        {
            ratio.push_back(drag[l][j]/rows[j].lbmDrag);
            if (ratio[j] < ratio[jMin]) jMin = j;
            if (ratio[j] > ratio[jMax]) jMax = j;
        }
        std::printf
        (
            "  %-16s %8s %8s %8s   #%d, #%d\n", laws[l].label.c_str(),
            ratioText(median(ratio)).c_str(), ratioText(ratio[jMin]).c_str(),
            ratioText(ratio[jMax]).c_str(),
            rows[jMin].sample, rows[jMax].sample
        );
    }
    for (std::size_t l = 0; l < laws.size(); ++l)
    {
        if (!laws[l].paperCheck)
        {
            continue;
        }
        std::vector<double> ratio;
        for (std::size_t j = 0; j < rows.size(); ++j)
        {
            if (!paperInconsistent(rows[j].sample))
            {
                ratio.push_back(drag[l][j]/rows[j].paperDiFeliceDrag);
            }
        }
        const auto mm = std::minmax_element(ratio.begin(), ratio.end());
        std::printf
        (
            "\n%s vs the paper's Di Felice column (%zu rows, #20 excluded): "
            "median %.4f, range %.4f .. %.4f\n",
            laws[l].label.c_str(), ratio.size(), median(ratio), *mm.first, *mm.second
        );
    }
    if (!skipped.empty())
    {
        std::printf("Not shown: %s (", corr::detail::join(skipped).c_str());
        std::string why;
        for (const auto& s : skipped)
        {
            why += (why.empty() ? "" : "; ") + s
              + (s == "none" ? ": K = 0" : ": coefficients required");
        }
        std::printf("%s)\n", why.c_str());
    }

    return exitOk;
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

    CsvOptions co;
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

    Table1Options to;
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

    const char* exitCodes =
        "Exit codes: 0 success; 1 bad input data or I/O error; 2 usage error\n";
    for (CLI::App* sub : {list, point, csv, table1})
    {
        sub->footer(exitCodes);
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
        std::fprintf
        (
            stderr, "dragCalc: error: %s\nRun with --help for more information.\n",
            e.what()
        );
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
        std::fprintf
        (
            stderr, "dragCalc: error: %s\nRun with --help for more information.\n", e.what()
        );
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
