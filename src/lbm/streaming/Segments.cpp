/*---------------------------------------------------------------------------*\
    Segments.cpp -- packet planning of the fused sweep: each interior row cut
    into fluid runs of whole vectors, IMB packets and runs of cells shared
    by two disks (Simulation::buildSegments).
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"

namespace lbm
{

void Simulation::buildSegments()
{
    // A row is cut where the kernel changes, and each run ends in one
    // masked vector: with the many short runs of a packing's row these
    // cost more than the IMB arithmetic itself.  So the IMB kernel runs on
    // "packets" of whole vectors: the cells of one or more disks, padded
    // with the fluid cells next to them (B = 0, where the IMB update is the
    // TRT one) and swallowing fluid gaps shorter than minFluidRun; fluid
    // runs are cut to whole vectors, their rest joins the next packet.
    // Only row ends and cells shared by two disks (generic path) leave
    // partial vectors.
    constexpr int vec = 8;
    constexpr int minFluidRun = 24;
    segments_.clear();
    rowSegment_.assign(grid_.ny + 1, 0);
    laneB_.clear();
    entryLane_.assign(solids_.entries.size(), -1);
    const int xEnd = grid_.nx - 1;
    for (int y = 0; y < grid_.ny; ++y)
    {
        rowSegment_[y] = static_cast<int>(segments_.size());
        if (setup_.bc.y == BoundaryY::wall && (y == 0 || y == grid_.ny - 1))
        {
            continue;  // every node of a wall row takes the generic path
        }
        // 0 fluid, 1 one disk, 2 shared
        auto kindOf = [&](int x)
        {
            const int sc = solids_.cellToSolid[grid_.index(x, y)];
            return sc < 0 ? 0 : solids_.cells[sc].count == 1 ? 1 : 2;
        };
        auto gapEnd = [&](int x)
        {
            while (x < xEnd && kindOf(x) == 0) { ++x; }
            return x;
        };
        int x = 1;
        while (x < xEnd)
        {
            const int k = kindOf(x);
            if (k == 2)
            {
                int x1 = x + 1;
                while (x1 < xEnd && kindOf(x1) == 2) { ++x1; }
                segments_.push_back({x, x1, 2, -1});
                x = x1;
                continue;
            }
            if (k == 0)
            {
                const int g1 = gapEnd(x);
                if (g1 == xEnd || g1 - x >= minFluidRun)
                {
                    const int x1 =
                        g1 == xEnd ? xEnd : x + (g1 - x) / vec * vec;
                    segments_.push_back({x, x1, 0, -1});
                    x = x1;
                    continue;
                }
            }
            // A packet from x
            const int p0 = x;
            bool solid = false;
            while (x < xEnd)
            {
                const int kx = kindOf(x);
                if (kx == 2)
                {
                    break;
                }
                if (kx == 1 || (x - p0) % vec != 0)
                {
                    solid = solid || kx == 1;
                    ++x;
                    continue;
                }
                const int g1 = gapEnd(x);
                if (g1 == xEnd || g1 - x >= minFluidRun)
                {
                    break;
                }
                x = g1;
            }
            if (!solid)
            {
                // Short fluid gap before a shared cell
                segments_.push_back({p0, x, 0, -1});
                continue;
            }
            const int lane0 = static_cast<int>(laneB_.size());
            segments_.push_back({p0, x, 1, lane0});
            for (int xl = p0; xl < x; ++xl)
            {
                const int sc = solids_.cellToSolid[grid_.index(xl, y)];
                if (sc >= 0)
                {
                    entryLane_[solids_.cells[sc].first] =
                        static_cast<int>(laneB_.size());
                }
                laneB_.push_back(sc >= 0 ? cellB_[sc] : 0.0);
            }
        }
    }
    rowSegment_[grid_.ny] = static_cast<int>(segments_.size());
    laneUsx_.assign(laneB_.size(), 0.0);
    laneUsy_.assign(laneB_.size(), 0.0);
    laneFx_.assign(laneB_.size(), 0.0);
    laneFy_.assign(laneB_.size(), 0.0);
}

} // namespace lbm
