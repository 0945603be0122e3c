/*---------------------------------------------------------------------------*\
    table1Print.cpp -- dragCalc table1: the printed tables and summary
    (see table1Report.hpp)
\*---------------------------------------------------------------------------*/

#include "cliInput.hpp"
#include "table1Report.hpp"

#include <algorithm>
#include <cstdio>

namespace dragCalc
{

namespace
{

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

void printTitle(const Table1Setup& setup, const std::string& input)
{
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
        displayName(input).c_str(), setup.length, setup.height, setup.hydrodynamicFactor,
        setup.rho, setup.mu
    );
}

//- Blocks of law indices: 2D laws and the paper check first, then 3D laws
//  four at a time
std::vector<std::vector<std::size_t>> lawBlocks(const std::vector<Table1Law>& laws)
{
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
    return blocks;
}

//- The left columns of row j: full in the first block, short in the
//  3D-law blocks; flag marks a row the paper got wrong
void printLeft(const Table1Results& t, std::size_t j, bool full, bool flag)
{
    const Table1Row& r = t.rows[j];
    if (full)
    {
        std::printf
        (
            "%3d%c%2g %4d %6.4f %6g %8.2f %5.2g %6.2f", r.sample, flag ? '*' : ' ',
            r.d*1e3, r.N, t.states[j].alphaF, r.gradient, r.U*1e4,
            corr::ReInterstitial(t.states[j]), r.lbmDrag*1e2
        );
    }
    else
    {
        std::printf
        (
            "%3d%c%2g %6.4f %6g %6.2f", r.sample, flag ? '*' : ' ', r.d*1e3,
            t.states[j].alphaF, r.gradient, r.lbmDrag*1e2
        );
    }
}

//- The two heading lines of a block
void printBlockHead(const Table1Results& t, const std::vector<std::size_t>& block, bool full)
{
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
    const char* const* head = full ? fullHead : shortHead;
    std::string title = head[0];
    for (std::size_t l : block)
    {
        char buf[64];
        std::snprintf
        (
            buf, sizeof buf, t.laws[l].paperCheck ? " | %-27s" : " | %-16s",
            t.laws[l].label.c_str()
        );
        title += buf;
    }
    title.erase(title.find_last_not_of(' ') + 1);
    std::printf("\n%s\n%s", title.c_str(), head[1]);
    for (std::size_t l : block)
    {
        std::printf(t.laws[l].paperCheck ? " |  1e-5N   paper  /paper" : " |  1e-2N   ratio");
    }
    std::printf("\n");
}

//- Law l's cells of row j
void printCells(const Table1Results& t, std::size_t l, std::size_t j)
{
    const Table1Row& r = t.rows[j];
    const double v = t.drag[l][j]/t.laws[l].unit;
    if (t.laws[l].paperCheck)
    {
        std::printf
        (
            " | %7.3f %7.2f %7s", v, r.paperDiFeliceDrag/t.laws[l].unit,
            ratioText(t.drag[l][j]/r.paperDiFeliceDrag).c_str()
        );
    }
    else
    {
        std::printf
        (
            " | %7s %7s", dragText(v).c_str(),
            ratioText(t.drag[l][j]/r.lbmDrag).c_str()
        );
    }
}

void printBlock(const Table1Results& t, const std::vector<std::size_t>& block, bool full)
{
    printBlockHead(t, block, full);
    bool anyFlag = false;
    for (std::size_t j = 0; j < t.rows.size(); ++j)
    {
        bool flag = false;
        for (std::size_t l : block)
        {
            flag = flag || (t.laws[l].paperCheck && paperInconsistent(t.rows[j].sample));
        }
        anyFlag = anyFlag || flag;
        printLeft(t, j, full, flag);
        for (std::size_t l : block)
        {
            printCells(t, l, j);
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

//- Median, min and max of law/LBM for every law, in the blocks' order
void printRatioSummary
(
    const Table1Results& t, const std::vector<std::vector<std::size_t>>& blocks
)
{
    std::printf
    (
        "\nSummary: ratio law/LBM over the %zu rows (LBM is the reference)\n"
        "  %-16s %8s %8s %8s   %s\n",
        t.rows.size(), "law", "median", "min", "max", "rows of min, max"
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
        for (std::size_t j = 0; j < t.rows.size(); ++j)
        {
            ratio.push_back(t.drag[l][j]/t.rows[j].lbmDrag);
            if (ratio[j] < ratio[jMin]) jMin = j;
            if (ratio[j] > ratio[jMax]) jMax = j;
        }
        std::printf
        (
            "  %-16s %8s %8s %8s   #%d, #%d\n", t.laws[l].label.c_str(),
            ratioText(median(ratio)).c_str(), ratioText(ratio[jMin]).c_str(),
            ratioText(ratio[jMax]).c_str(),
            t.rows[jMin].sample, t.rows[jMax].sample
        );
    }
}

//- The paper-check law against the paper's own Di Felice column
void printPaperCheck(const Table1Results& t)
{
    for (std::size_t l = 0; l < t.laws.size(); ++l)
    {
        if (!t.laws[l].paperCheck)
        {
            continue;
        }
        std::vector<double> ratio;
        for (std::size_t j = 0; j < t.rows.size(); ++j)
        {
            if (!paperInconsistent(t.rows[j].sample))
            {
                ratio.push_back(t.drag[l][j]/t.rows[j].paperDiFeliceDrag);
            }
        }
        const auto mm = std::minmax_element(ratio.begin(), ratio.end());
        std::printf
        (
            "\n%s vs the paper's Di Felice column (%zu rows, #20 excluded): "
            "median %.4f, range %.4f .. %.4f\n",
            t.laws[l].label.c_str(), ratio.size(), median(ratio), *mm.first, *mm.second
        );
    }
}

void printSkipped(const std::vector<std::string>& skipped)
{
    if (skipped.empty())
    {
        return;
    }
    std::printf("Not shown: %s (", corr::detail::join(skipped).c_str());
    std::string why;
    for (const auto& s : skipped)
    {
        why += (why.empty() ? "" : "; ") + s
          + (s == "none" ? ": K = 0" : ": coefficients required");
    }
    std::printf("%s)\n", why.c_str());
}

} // namespace


void printTable1(const Table1Results& t, const std::string& input)
{
    printTitle(t.setup, input);
    const std::vector<std::vector<std::size_t>> blocks = lawBlocks(t.laws);
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
        printBlock(t, blocks[b], b == 0);
    }
    printRatioSummary(t, blocks);
    printPaperCheck(t);
    printSkipped(t.skipped);
}

} // namespace dragCalc
