#include "neighbour/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace dem
{

namespace
{

int cellIndex(double x, double lo, double h, int n)
{
    // clamped before the conversion: a disk far outside an open side
    // (escaped, or a damaged restart state; NaN too) would overflow the int
    const double c = std::floor((x - lo)/h);
    return !(c > 0.0) ? 0 : c >= n - 1 ? n - 1 : static_cast<int>(c);
}

//- Particles sorted into a grid of cells at least cut wide
struct CellGrid
{
    int nc[2];
    double h[2];
    //- cell of each particle; cell c holds members[start[c] .. start[c+1])
    std::vector<int> cellOf, start, members;
};

CellGrid binParticles(const ParticleSet& p, const Domain& dom, double cut)
{
    const int n = static_cast<int>(p.size());
    const Vec2 L = dom.length();
    CellGrid g;
    // At most ~2 cells per particle and per direction
    const int maxCells = std::max(1, static_cast<int>(std::sqrt(4.0*n)));
    for (int d = 0; d < 2; ++d)
    {
        const double cells = L[d]/cut;   // NaN-safe clamp, then convert
        g.nc[d] = !(cells >= 1.0) ? 1
                : cells >= maxCells ? maxCells : static_cast<int>(cells);
        g.h[d] = L[d]/g.nc[d];
    }

    // Counting sort of the particles into cells (stable: ascending index)
    const int ncell = g.nc[0]*g.nc[1];
    g.cellOf.resize(n);
    g.start.assign(ncell + 1, 0);
    g.members.resize(n);
    for (int i = 0; i < n; ++i)
    {
        Vec2 xi = p.x[i];
        dom.wrap(xi);
        const int cx = cellIndex(xi.x(), dom.lo.x(), g.h[0], g.nc[0]);
        const int cy = cellIndex(xi.y(), dom.lo.y(), g.h[1], g.nc[1]);
        g.cellOf[i] = cx + g.nc[0]*cy;
        ++g.start[g.cellOf[i] + 1];
    }
    for (int c = 0; c < ncell; ++c) g.start[c + 1] += g.start[c];
    std::vector<int> fill(g.start.begin(), g.start.end() - 1);
    for (int i = 0; i < n; ++i) g.members[fill[g.cellOf[i]]++] = i;
    return g;
}

//- The distinct cells around cell (cx, cy), itself included, ascending
void neighbourCells
(
    const CellGrid& g, const Domain& dom, int cx, int cy,
    std::vector<int>& nbCells
)
{
    const int* const nc = g.nc;
    nbCells.clear();
    for (int dy = -1; dy <= 1; ++dy)
    {
        int y = cy + dy;
        if (y < 0 || y >= nc[1])
        {
            if (!dom.periodicY) continue;
            y = (y + nc[1]) % nc[1];
        }
        for (int dx = -1; dx <= 1; ++dx)
        {
            int x = cx + dx;
            if (x < 0 || x >= nc[0])
            {
                if (!dom.periodicX) continue;
                x = (x + nc[0]) % nc[0];
            }
            nbCells.push_back(x + nc[0]*y);
        }
    }
    std::sort(nbCells.begin(), nbCells.end());
    nbCells.erase
    (
        std::unique(nbCells.begin(), nbCells.end()), nbCells.end()
    );
}

} // namespace


std::vector<std::pair<int, int>> linkedCellPairs
(
    const ParticleSet& p, const Domain& dom, double skin
)
{
    std::vector<std::pair<int, int>> out;
    const int n = static_cast<int>(p.size());
    if (n < 2) return out;

    const double rmax = p.maxRadius();
    const double cut = 2.0*rmax + skin;
    const Vec2 L = dom.length();
    for (int d = 0; d < 2; ++d)
    {
        if (dom.periodic(d) && L[d] < 2.0*cut)
        {
            throw InputError(std::string("periodic box length in ")
                + (d == 0 ? "x" : "y")
                + " must be at least twice the largest diameter + skin");
        }
    }
    const CellGrid g = binParticles(p, dom, cut);

    // pairs (i, j > i) within r_i + r_j + skin, sorted by i then j
    std::vector<int> nbCells;
    std::vector<int> segment;
    for (int i = 0; i < n; ++i)
    {
        const int cx = g.cellOf[i] % g.nc[0];
        const int cy = g.cellOf[i] / g.nc[0];
        neighbourCells(g, dom, cx, cy, nbCells);
        segment.clear();
        for (int c : nbCells)
        {
            for (int k = g.start[c]; k < g.start[c + 1]; ++k)
            {
                const int j = g.members[k];
                if (j <= i) continue;
                const double rc = p.radius[i] + p.radius[j] + skin;
                const Vec2 d = dom.minimumImage(p.x[j] - p.x[i]);
                if (d.squaredNorm() < rc*rc) segment.push_back(j);
            }
        }
        std::sort(segment.begin(), segment.end());
        for (int j : segment) out.emplace_back(i, j);
    }
    return out;
}


std::vector<std::pair<int, int>> bruteForcePairs
(
    const ParticleSet& p, const Domain& dom, double skin
)
{
    std::vector<std::pair<int, int>> out;
    const int n = static_cast<int>(p.size());
    for (int i = 0; i < n; ++i)
    {
        for (int j = i + 1; j < n; ++j)
        {
            const double rc = p.radius[i] + p.radius[j] + skin;
            const Vec2 d = dom.minimumImage(p.x[j] - p.x[i]);
            if (d.squaredNorm() < rc*rc) out.emplace_back(i, j);
        }
    }
    return out;
}


bool NeighbourList::needsRebuild(const ParticleSet& p, const Domain& dom) const
{
    if (nBuilds_ == 0 || xBuild_.size() != p.size()) return true;
    double maxMove = 0.0;
    double maxGrow = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vec2 d = dom.minimumImage(p.x[i] - xBuild_[i]);
        maxMove = std::max(maxMove, d.squaredNorm());
        maxGrow = std::max(maxGrow, p.radius[i] - rBuild_[i]);
    }
    // pair gap shrinks by at most 2 maxMove + 2 maxGrow
    return 2.0*(std::sqrt(maxMove) + maxGrow) >= skin_;
}


double NeighbourList::maxDisplacement
(
    const ParticleSet& p, const Domain& dom
) const
{
    double m = 0.0;
    for (std::size_t i = 0; i < p.size() && i < xBuild_.size(); ++i)
    {
        m = std::max(m, dom.minimumImage(p.x[i] - xBuild_[i]).squaredNorm());
    }
    return std::sqrt(m);
}


void NeighbourList::build(const ParticleSet& p, const Domain& dom)
{
    const auto cand = linkedCellPairs(p, dom, skin_);
    std::vector<PairEntry> fresh;
    fresh.reserve(cand.size());
    // merge history: both lists sorted by (i, j)
    std::size_t k = 0;
    for (const auto& [i, j] : cand)
    {
        PairEntry e{i, j, ContactHistory{}, 0.0, 0.0, 0.0};
        while
        (
            k < pairs_.size()
         && (pairs_[k].i < i || (pairs_[k].i == i && pairs_[k].j < j))
        )
        {
            ++k;
        }
        if (k < pairs_.size() && pairs_[k].i == i && pairs_[k].j == j)
        {
            e.history = pairs_[k].history;
        }
        fresh.push_back(e);
    }
    pairs_.swap(fresh);

    xBuild_ = p.x;
    rBuild_ = p.radius;
    ++nBuilds_;
    updatePairConstants(p);
}


void NeighbourList::updatePairConstants(const ParticleSet& p)
{
    for (PairEntry& e : pairs_)
    {
        const double invSum = p.invMass[e.i] + p.invMass[e.j];
        e.meff = invSum > 0.0
            ? 1.0/invSum
            : p.mass[e.i]*p.mass[e.j]/(p.mass[e.i] + p.mass[e.j]);
        e.sqrtMeff = std::sqrt(e.meff);
        e.reff = p.radius[e.i]*p.radius[e.j]/(p.radius[e.i] + p.radius[e.j]);
    }
    constVersion_ = p.version;
}


void NeighbourList::restore
(
    std::vector<PairEntry> pairs,
    std::vector<Vec2> xBuild,
    std::vector<double> rBuild,
    long builds,
    const ParticleSet& p
)
{
    pairs_ = std::move(pairs);
    xBuild_ = std::move(xBuild);
    rBuild_ = std::move(rBuild);
    nBuilds_ = builds;
    updatePairConstants(p);
}


void NeighbourList::clear()
{
    pairs_.clear();
    xBuild_.clear();
    rBuild_.clear();
    nBuilds_ = 0;
}

} // namespace dem
