// Time step of the D2Q9 IMB solver (Simulation.hpp)
#include "Simulation.hpp"

#include "collision/equilibrium.hpp"
#include "imb/NobleTorczynski.hpp"
#include "streaming/FluidKernel.hpp"

#include <algorithm>
#include <type_traits>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace lbm
{

namespace
{

Simulation::Collision makeCollision(const LatticeSetup& s)
{
    if (!(s.tau > 0.5))
    {
        throw std::invalid_argument("tau must be > 0.5");
    }
    if (s.collision == "BGK")
    {
        return Bgk(s.tau);
    }
    if (s.collision == "TRT")
    {
        if (!(s.Lambda > 0.0))
        {
            throw std::invalid_argument("TRT Lambda must be > 0");
        }
        return Trt(s.tau, s.Lambda);
    }
    throw std::invalid_argument
    (
        "unknown collision '" + s.collision + "' (valid: BGK, TRT)"
    );
}


//- Gather the nine populations of node (x, y) through the boundary hook
inline void gatherGeneral(const PdfField& pdf, const Grid& g,
                          const BoundarySetup& bc, int x, int y, double f[9])
{
    const std::size_t n = g.index(x, y);
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        int sx, sy;
        switch (linkSource(x, y, i, g.nx, g.ny, bc, sx, sy))
        {
            case LinkKind::interior:
                f[i] = pdf.src(i)[g.index(sx, sy)];
                break;
            case LinkKind::bounceBack:
                // Half-way bounce-back: what left towards the wall returns
                f[i] = pdf.src(D2Q9::opposite(i))[n];
                break;
            case LinkKind::open:
                // Unknown, overwritten by Zou-He below
                f[i] = pdf.src(i)[n];
                break;
        }
    }
    if (bc.x == BoundaryX::pressure)
    {
        if (x == 0)
        {
            zouHeWest(f, bc.rhoIn);
        }
        else if (x == g.nx - 1)
        {
            zouHeEast(f, bc.rhoOut);
        }
    }
}


//- Zou-He on the pressure columns (the unknown populations are overwritten
//  whatever they were)
inline void zouHe(double f[9], const Grid& g, const BoundarySetup& bc, int x)
{
    if (bc.x == BoundaryX::pressure)
    {
        if (x == 0)
        {
            zouHeWest(f, bc.rhoIn);
        }
        else if (x == g.nx - 1)
        {
            zouHeEast(f, bc.rhoOut);
        }
    }
}


//- AA pattern, natural layout: slot[i] is where f_i of node (x, y) is read
//  from (the source node's population i, the node's own -i at a wall) and
//  where its f*_-i is put back; an open link (pressure end) gets its own
//  slot of the side buffer
inline void linkSlots(PdfField& pdf, const Grid& g, const BoundarySetup& bc,
                      double* side, int x, int y, double* slot[9])
{
    const std::size_t n = g.index(x, y);
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        int sx, sy;
        switch (linkSource(x, y, i, g.nx, g.ny, bc, sx, sy))
        {
            case LinkKind::interior:
                slot[i] = pdf.src(i) + g.index(sx, sy);
                break;
            case LinkKind::bounceBack:
                slot[i] = pdf.src(D2Q9::opposite(i)) + n;
                break;
            case LinkKind::open:
                slot[i] = side + (2 * y + (x == 0 ? 0 : 1)) * D2Q9::Q + i;
                break;
        }
    }
}


//- Collide one node (Eq. 14); writes post-collision populations to out and
//  the per-entry forces on the disks
template<class C>
inline void collideNode
(
    const C& coll,
    const double f[9],
    double gx, double gy,
    int solid,
    const SolidMap& sm,
    const std::vector<double>& cellB,
    const std::vector<double>& entryB,
    const std::vector<Disk>& disks,
    bool forceOnSolid,
    double* entryFx, double* entryFy,
    double out[9],
    double& rho, double& ux, double& uy
)
{
    double jx, jy;
    moments(f, rho, jx, jy);
    const double B = solid < 0 ? 0.0 : cellB[solid];
    const double wF = forceOnSolid ? 1.0 : 1.0 - B;
    const double Fx = wF * gx;
    const double Fy = wF * gy;
    ux = (jx + 0.5 * Fx) / rho;
    uy = (jy + 0.5 * Fy) / rho;
    double delta[9];
    coll.relax(f, rho, ux, uy, Fx, Fy, 1.0 - B, delta);
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        out[i] = f[i] + delta[i];
    }
    // Rest population from mass conservation (see FluidKernel.hpp)
    auto closeMass = [&]()
    {
        out[0] = rho - (out[1] + out[2] + out[3] + out[4] + out[5] + out[6]
            + out[7] + out[8]);
    };
    if (solid < 0)
    {
        closeMass();
        return;
    }
    const SolidCell& sc = sm.cells[solid];
    double feqU[9];
    equilibria(rho, ux, uy, feqU);
    for (int e = sc.first; e < sc.first + sc.count; ++e)
    {
        const SolidEntry& en = sm.entries[e];
        const Disk& d = disks[en.body];
        // Solid velocity at the node: v + omega x r (2D)
        const double usx = d.vx - d.omega * en.ry;
        const double usy = d.vy + d.omega * en.rx;
        const double Bb = entryB[e];
        double feqS[9];
        equilibria(rho, usx, usy, feqS);
        double mx = 0.0;
        double my = 0.0;
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            // Omega^S of Eq. 16 (= solidCollision(), with shared equilibria)
            const int o = D2Q9::opposite(i);
            const double os = Bb * (f[o] - f[i] + feqS[i] - feqU[o]);
            out[i] += os;
            mx += os * D2Q9::cx(i);
            my += os * D2Q9::cy(i);
        }
        // Momentum gained by the fluid, taken from the disk (Eq. 17)
        entryFx[e] = -mx;
        entryFy[e] = -my;
    }
    closeMass();
}

} // namespace


Kernel kernelFromName(const std::string& s)
{
    if (s == "AA") { return Kernel::AA; }
    if (s == "pull") { return Kernel::pull; }
    throw std::invalid_argument
    (
        "unknown kernel '" + s + "' (valid: AA, pull)"
    );
}


ForceWeighting forceWeightingFromName(const std::string& s)
{
    if (s == "fluid") { return ForceWeighting::fluid; }
    if (s == "mixture") { return ForceWeighting::mixture; }
    throw std::invalid_argument
    (
        "unknown body-force weighting '" + s + "' (valid: fluid, mixture)"
    );
}


Simulation::Simulation(const LatticeSetup& s, std::vector<Disk> disks)
:
    setup_(s),
    grid_(s.grid),
    pdf_(s.grid, s.kernel == Kernel::pull),
    side_(2 * static_cast<std::size_t>(s.grid.ny) * D2Q9::Q, 0.0),
    collision_(makeCollision(s)),
    rho_(s.grid.size(), s.rho0),
    ux_(s.grid.size(), s.ux0),
    uy_(s.grid.size(), s.uy0)
{
    if (grid_.nx < 2 || grid_.ny < 2)
    {
        throw std::invalid_argument("lattice needs at least 2 x 2 cells");
    }
    setDisks(std::move(disks), true);
    initialise(s.rho0, s.ux0, s.uy0);
}


void Simulation::initialise(double rho, double ux, double uy)
{
    double feq[9];
    equilibria(rho, ux, uy, feq);
    swapped_ = false;
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        double* p = pdf_.src(i);
        for (std::size_t n = 0; n < grid_.size(); ++n)
        {
            p[n] = feq[i];
        }
    }
}


void Simulation::updateSolidVelocities()
{
    // v + omega x r of each packet lane, for the solid term (the generic
    // path computes its own from the disks)
    solidsMoving_ = false;
    for (std::size_t e = 0; e < solids_.entries.size(); ++e)
    {
        const int l = entryLane_[e];
        if (l < 0)
        {
            continue;
        }
        const SolidEntry& en = solids_.entries[e];
        const Disk& d = disks_[en.body];
        laneUsx_[l] = d.vx - d.omega * en.ry;
        laneUsy_[l] = d.vy + d.omega * en.rx;
        solidsMoving_ = solidsMoving_ || laneUsx_[l] != 0.0
            || laneUsy_[l] != 0.0;
    }
}


void Simulation::setDisks(std::vector<Disk> disks, bool geometryChanged)
{
    disks_ = std::move(disks);
    if (!geometryChanged && !solids_.cellToSolid.empty())
    {
        updateSolidVelocities();
        return;
    }
    // The per-entry exchanges of the old map are gone: the disks keep the
    // forces they were given
    forcesStale_ = false;
    solids_ = buildSolidMap
    (
        grid_, disks_,
        setup_.bc.x == BoundaryX::periodic,
        setup_.bc.y == BoundaryY::periodic
    );
    cellB_.resize(solids_.cells.size());
    entryB_.resize(solids_.entries.size());
    entryFx_.assign(solids_.entries.size(), 0.0);
    entryFy_.assign(solids_.entries.size(), 0.0);
    for (std::size_t s = 0; s < solids_.cells.size(); ++s)
    {
        const SolidCell& c = solids_.cells[s];
        cellB_[s] = weightB(c.eps, setup_.tau);
        double sum = 0.0;
        for (int e = c.first; e < c.first + c.count; ++e)
        {
            sum += solids_.entries[e].eps;
        }
        // Disks share the cell's B in proportion to their own fractions
        for (int e = c.first; e < c.first + c.count; ++e)
        {
            entryB_[e] = cellB_[s] * solids_.entries[e].eps / sum;
        }
    }
    buildSegments();
    updateSolidVelocities();
}


void Simulation::buildSegments()
{
    // A row is cut where the kernel changes; each run ends in one masked
    // vector, which with ~25 runs a row (disks of ~15 cells, 800 cells)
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


double Simulation::B(std::size_t n) const
{
    const int s = solids_.cellToSolid[n];
    return s < 0 ? 0.0 : cellB_[s];
}


template<class C, bool StoreMacro, kernel::Access A>
void Simulation::sweep(const C& coll)
{
    using kernel::Access;
    const Grid g = grid_;
    const BoundarySetup bc = setup_.bc;
    const double gx = setup_.gx;
    const double gy = setup_.gy;
    const bool wallY = bc.y == BoundaryY::wall;
    const bool pressureX = bc.x == BoundaryX::pressure;
    const bool forceOnSolid =
        setup_.forceWeighting == ForceWeighting::mixture;
    // No body force (pressure-driven): kernels without the Guo terms
    const bool force = gx != 0.0 || gy != 0.0;
    double* eFx = entryFx_.data();
    double* eFy = entryFy_.data();
    double* side = side_.data();
    // BGK is TRT with equal rates
    double oP, oM;
    if constexpr (std::is_same_v<C, Bgk>)
    {
        oP = coll.omega();
        oM = coll.omega();
    }
    else
    {
        oP = coll.omegaPlus();
        oM = coll.omegaMinus();
    }

    // Small lattices (tests) are faster serial than with a fork-join.
    // Rows are dealt out in small chunks: solid cells (about twice the
    // cost of fluid ones) are unevenly spread over the rows; the same
    // static chunks first touched the pages (PdfField)
    #pragma omp parallel for schedule(static, PdfField::rowChunk) \
        if (g.size() > 8192)
    for (int y = 0; y < g.ny; ++y)
    {
        const std::size_t row0 = g.index(0, y);
        // Collide one node through the generic path
        auto collide = [&](std::size_t n, const double f[9], double out[9])
        {
            double rho, ux, uy;
            collideNode
            (
                coll, f, gx, gy, solids_.cellToSolid[n], solids_, cellB_,
                entryB_, disks_, forceOnSolid, eFx, eFy, out, rho, ux, uy
            );
            if constexpr (StoreMacro)
            {
                rho_[n] = rho;
                ux_[n] = ux;
                uy_[n] = uy;
            }
        };
        // A node on the domain edge: the boundary hook
        auto edgeNode = [&](int x)
        {
            const std::size_t n = row0 + x;
            double f[9], out[9];
            if constexpr (A == Access::pull)
            {
                gatherGeneral(pdf_, g, bc, x, y, f);
                collide(n, f, out);
                for (int i = 0; i < D2Q9::Q; ++i) { pdf_.dst(i)[n] = out[i]; }
            }
            else if constexpr (A == Access::aaNonlocal)
            {
                // Read each link from its slot, return f*_-i to it
                double* slot[9];
                linkSlots(pdf_, g, bc, side, x, y, slot);
                for (int i = 0; i < D2Q9::Q; ++i) { f[i] = *slot[i]; }
                zouHe(f, g, bc, x);
                collide(n, f, out);
                for (int i = 0; i < D2Q9::Q; ++i)
                {
                    *slot[i] = out[D2Q9::opposite(i)];
                }
            }
            else
            {
                // Local; walls and periodic wraps were done by the
                // previous (nonlocal) step
                for (int i = 0; i < D2Q9::Q; ++i)
                {
                    f[i] = pdf_.src(D2Q9::opposite(i))[n];
                }
                zouHe(f, g, bc, x);
                collide(n, f, out);
                for (int i = 0; i < D2Q9::Q; ++i) { pdf_.src(i)[n] = out[i]; }
            }
        };
        if (wallY && (y == 0 || y == g.ny - 1))
        {
            for (int x = 0; x < g.nx; ++x) { edgeNode(x); }
            continue;
        }
        // Interior x = 1 .. nx-2: every source is inside in x, rows are
        // wrapped in y through per-row offsets
        double* src[9];
        double* dst[9];
        std::ptrdiff_t off[9];
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            src[i] = pdf_.src(i);
            dst[i] = A == Access::pull ? pdf_.dst(i) : pdf_.src(i);
            const std::size_t srcRow =
                g.index(0, Grid::wrap(y - D2Q9::cy(i), g.ny));
            off[i] = static_cast<std::ptrdiff_t>(row0)
                - static_cast<std::ptrdiff_t>(srcRow) + D2Q9::cx(i);
        }
        // Node k of the interior kernels is x = k + 1
        const std::size_t base = row0 + 1;
        const kernel::RowArgs a = kernel::rowArgs<A>
        (
            src, dst, base, off, rho_.data(), ux_.data(), uy_.data()
        );
        auto fluidRun = [&](const kernel::RowArgs& ra, std::size_t n0,
                            std::size_t n1)
        {
            if constexpr (std::is_same_v<C, Bgk>)
            {
                if (force)
                {
                    kernel::bgkRun<A, StoreMacro, true>(ra, n0, n1, oP, gx,
                                                        gy);
                }
                else
                {
                    kernel::bgkRun<A, StoreMacro, false>(ra, n0, n1, oP, gx,
                                                         gy);
                }
            }
            else if (force)
            {
                kernel::trtRun<A, StoreMacro, true>(ra, n0, n1, oP, oM, gx,
                                                    gy);
            }
            else
            {
                kernel::trtRun<A, StoreMacro, false>(ra, n0, n1, oP, oM, gx,
                                                     gy);
            }
        };
        // End nodes: Zou-He and solid ones take the boundary hook; fluid
        // ones of a periodic x run the fast kernel with the x links
        // wrapped (the generic path is ~20x slower per node: 5 % of a
        // periodic 800 x 200 sweep)
        for (int x : {0, g.nx - 1})
        {
            const std::size_t n = row0 + x;
            if (pressureX || solids_.cellToSolid[n] >= 0)
            {
                edgeNode(x);
                continue;
            }
            std::ptrdiff_t offEdge[9];
            for (int i = 0; i < D2Q9::Q; ++i)
            {
                offEdge[i] = off[i];
                if (x == 0 && D2Q9::cx(i) == 1) { offEdge[i] -= g.nx; }
                if (x == g.nx - 1 && D2Q9::cx(i) == -1) { offEdge[i] += g.nx; }
            }
            fluidRun
            (
                kernel::rowArgs<A>
                (
                    src, dst, n, offEdge, rho_.data(), ux_.data(), uy_.data()
                ),
                0, 1
            );
        }
        // The IMB kernel on a packet; moving: std::bool_constant
        auto packetRun = [&](auto moving, const kernel::SolidArgs& sa,
                             std::size_t n0, std::size_t n1)
        {
            constexpr bool M = decltype(moving)::value;
            if (!force)
            {
                kernel::solidRun<A, StoreMacro, false, false, M>
                (
                    a, sa, n0, n1, oP, oM, gx, gy
                );
            }
            else if (forceOnSolid)
            {
                kernel::solidRun<A, StoreMacro, true, true, M>
                (
                    a, sa, n0, n1, oP, oM, gx, gy
                );
            }
            else
            {
                kernel::solidRun<A, StoreMacro, true, false, M>
                (
                    a, sa, n0, n1, oP, oM, gx, gy
                );
            }
        };
        kernel::SolidArgs sa;
        for (int k = rowSegment_[y]; k < rowSegment_[y + 1]; ++k)
        {
            const Segment& sg = segments_[k];
            // Kernel indices (node k is x = k + 1)
            const std::size_t n0 = sg.x0 - 1;
            const std::size_t n1 = sg.x1 - 1;
            if (sg.kind == 0)
            {
                fluidRun(a, n0, n1);
            }
            else if (sg.kind == 1)
            {
                sa.B = laneB_.data() + sg.lane0;
                sa.usx = laneUsx_.data() + sg.lane0;
                sa.usy = laneUsy_.data() + sg.lane0;
                sa.fx = laneFx_.data() + sg.lane0;
                sa.fy = laneFy_.data() + sg.lane0;
                if (solidsMoving_)
                {
                    packetRun(std::true_type{}, sa, n0, n1);
                }
                else
                {
                    packetRun(std::false_type{}, sa, n0, n1);
                }
            }
            else
            {
                for (std::size_t n = n0; n < n1; ++n)
                {
                    double f[9], out[9];
                    kernel::load<A>(a, n, f, kernel::Seq{});
                    collide(base + n, f, out);
                    kernel::store<A>(a, n, out, kernel::Seq{});
                }
            }
        }
    }
    if constexpr (A == Access::pull)
    {
        pdf_.swap();
    }
    else
    {
        swapped_ = !swapped_;
    }
}


void Simulation::step(bool storeMacro)
{
    using kernel::Access;
    std::visit
    (
        [&](const auto& c)
        {
            using C = std::decay_t<decltype(c)>;
            if (setup_.kernel == Kernel::pull)
            {
                if (storeMacro) { sweep<C, true, Access::pull>(c); }
                else { sweep<C, false, Access::pull>(c); }
            }
            else if (swapped_)
            {
                if (storeMacro) { sweep<C, true, Access::aaLocal>(c); }
                else { sweep<C, false, Access::aaLocal>(c); }
            }
            else
            {
                if (storeMacro) { sweep<C, true, Access::aaNonlocal>(c); }
                else { sweep<C, false, Access::aaNonlocal>(c); }
            }
        },
        collision_
    );
    forcesStale_ = true;
    ++step_;
}


void Simulation::permuteLayout(bool toSwapped) const
{
    const Grid g = grid_;
    double* side = side_.data();
    #pragma omp parallel for schedule(static, PdfField::rowChunk) \
        if (g.size() > 8192)
    for (int y = 0; y < g.ny; ++y)
    {
        for (int x = 0; x < g.nx; ++x)
        {
            const std::size_t n = g.index(x, y);
            double* slot[9];
            linkSlots(pdf_, g, setup_.bc, side, x, y, slot);
            for (int i = 1; i < D2Q9::Q; ++i)
            {
                // Natural home of the population the nonlocal step puts
                // into slot[i]: f*_-i of this node
                double* home = pdf_.src(D2Q9::opposite(i)) + n;
                if (slot[i] == home)
                {
                    continue;  // wall: bounced back in place
                }
                const bool open = slot[i] >= side
                    && slot[i] < side + side_.size();
                if (open)
                {
                    if (toSwapped) { *slot[i] = *home; }
                    else { *home = *slot[i]; }
                }
                else if (i == 1 || i == 2 || i == 5 || i == 6)
                {
                    // Interior link: one swap serves this link and the
                    // opposite link of the source node (x - c_i, -i)
                    std::swap(*slot[i], *home);
                }
            }
        }
    }
}


void Simulation::naturalLayout() const
{
    if (swapped_)
    {
        permuteLayout(false);
        swapped_ = false;
    }
}


void Simulation::stream()
{
    naturalLayout();
    const Grid g = grid_;
    // The AA pattern has no second lattice: stream into a copy
    std::vector<double> streamed(D2Q9::Q * g.size());
    for (int y = 0; y < g.ny; ++y)
    {
        for (int x = 0; x < g.nx; ++x)
        {
            double f[9];
            gatherGeneral(pdf_, g, setup_.bc, x, y, f);
            const std::size_t n = g.index(x, y);
            for (int i = 0; i < D2Q9::Q; ++i)
            {
                streamed[i * g.size() + n] = f[i];
            }
        }
    }
    std::copy(streamed.begin(), streamed.end(), pdf_.src(0));
}


template<class C>
void Simulation::collideInPlace(const C& coll)
{
    for (std::size_t n = 0; n < grid_.size(); ++n)
    {
        double f[9];
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            f[i] = pdf_.src(i)[n];
        }
        double out[9];
        collideNode
        (
            coll, f, setup_.gx, setup_.gy, solids_.cellToSolid[n], solids_,
            cellB_, entryB_, disks_,
            setup_.forceWeighting == ForceWeighting::mixture,
            entryFx_.data(), entryFy_.data(), out,
            rho_[n], ux_[n], uy_[n]
        );
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            pdf_.src(i)[n] = out[i];
        }
    }
    // Where reduceForces looks for the packet cells' forces
    for (std::size_t e = 0; e < entryLane_.size(); ++e)
    {
        if (entryLane_[e] >= 0)
        {
            laneFx_[entryLane_[e]] = entryFx_[e];
            laneFy_[entryLane_[e]] = entryFy_[e];
        }
    }
}


void Simulation::collide(bool)
{
    naturalLayout();
    std::visit([&](const auto& c) { collideInPlace(c); }, collision_);
    forcesStale_ = true;
    ++step_;
}


void Simulation::reduceForces() const
{
    if (!forcesStale_)
    {
        return;
    }
    forcesStale_ = false;
    for (Disk& d : disks_)
    {
        d.fx = 0.0;
        d.fy = 0.0;
        d.torque = 0.0;
    }
    // Fixed order (cell index, then disk): thread-count independent
    for (std::size_t e = 0; e < solids_.entries.size(); ++e)
    {
        const SolidEntry& en = solids_.entries[e];
        Disk& d = disks_[en.body];
        const int l = entryLane_[e];
        const double fx = l >= 0 ? laneFx_[l] : entryFx_[e];
        const double fy = l >= 0 ? laneFy_[l] : entryFy_[e];
        d.fx += fx;
        d.fy += fy;
        d.torque += en.rx * fy - en.ry * fx;
    }
}


void Simulation::computeMacroFromPdf()
{
    naturalLayout();
    for (std::size_t n = 0; n < grid_.size(); ++n)
    {
        double f[9];
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            f[i] = pdf_.src(i)[n];
        }
        double r, jx, jy;
        moments(f, r, jx, jy);
        rho_[n] = r;
        ux_[n] = jx / r;
        uy_[n] = jy / r;
    }
}


double Simulation::totalMass() const
{
    naturalLayout();
    double m = 0.0;
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        const double* p = pdf_.src(i);
        for (std::size_t n = 0; n < grid_.size(); ++n)
        {
            m += p[n];
        }
    }
    return m;
}


void Simulation::totalMomentum(double& px, double& py) const
{
    naturalLayout();
    px = 0.0;
    py = 0.0;
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        const double* p = pdf_.src(i);
        double s = 0.0;
        for (std::size_t n = 0; n < grid_.size(); ++n)
        {
            s += p[n];
        }
        px += s * D2Q9::cx(i);
        py += s * D2Q9::cy(i);
    }
}


void Simulation::totalForce(double& fx, double& fy) const
{
    fx = 0.0;
    fy = 0.0;
    reduceForces();
    for (const Disk& d : disks_)
    {
        fx += d.fx;
        fy += d.fy;
    }
}


double Simulation::columnFlux(int x) const
{
    double q = 0.0;
    for (int y = 0; y < grid_.ny; ++y)
    {
        const std::size_t n = grid_.index(x, y);
        q += rho_[n] * ux_[n];
    }
    return q / grid_.ny;
}


double Simulation::linkFlux(int x) const
{
    const Grid& g = grid_;
    if (x < 0 || x >= g.nx - 1)
    {
        throw std::out_of_range
        (
            "linkFlux: plane after column " + std::to_string(x)
          + " is outside the lattice (valid: 0 .. " + std::to_string(g.nx - 2)
          + ")"
        );
    }
    // Population f*_i of the source that streams into node n along an
    // interior link: in the natural layout at the source, in the swapped
    // one already in slot (-i, n) (see FluidKernel.hpp)
    auto arriving = [&](int i, std::size_t n, int sx, int sy)
    {
        return swapped_ ? pdf_.src(D2Q9::opposite(i))[n]
                        : pdf_.src(i)[g.index(sx, sy)];
    };
    double q = 0.0;
    for (int y = 0; y < g.ny; ++y)
    {
        for (int i = 1; i < D2Q9::Q; ++i)
        {
            // Right-movers into column x + 1 from x, left-movers into x
            // from x + 1 (links bounced at a wall do not cross)
            const int cx = D2Q9::cx(i);
            if (cx == 0)
            {
                continue;
            }
            const int xd = cx > 0 ? x + 1 : x;
            int sx, sy;
            if
            (
                linkSource(xd, y, i, g.nx, g.ny, setup_.bc, sx, sy)
             == LinkKind::interior
             && sx == xd - cx
            )
            {
                q += cx * arriving(i, g.index(xd, y), sx, sy);
            }
        }
    }
    return q / g.ny;
}


namespace
{

constexpr char checkpointMagic[8] = {'L', 'B', 'M', 'I', 'M', 'B', '0', '2'};

//- The populations are always stored in the natural layout, so pull and AA
//  runs read each other's checkpoints; an AA run in the swapped layout
//  records that, and is restored into it (a run that alternates layouts
//  continues with the same sequence of sweeps)
struct CheckpointHeader
{
    char magic[8];
    std::int64_t nx, ny, step, nDisks;
    double tau, Lambda, gx, gy;
    std::int64_t collision;  // 0 BGK, 1 TRT
    std::int64_t swapped;    // AA layout at the time of writing
};

} // namespace


void Simulation::writeCheckpoint(const std::string& path,
                                 const std::string& extra) const
{
    CheckpointHeader h{};
    std::memcpy(h.magic, checkpointMagic, 8);
    h.nx = grid_.nx;
    h.ny = grid_.ny;
    h.step = step_;
    reduceForces();
    h.nDisks = static_cast<std::int64_t>(disks_.size());
    h.tau = setup_.tau;
    h.Lambda = setup_.Lambda;
    h.gx = setup_.gx;
    h.gy = setup_.gy;
    h.collision = setup_.collision == "TRT" ? 1 : 0;
    h.swapped = swapped_ ? 1 : 0;
    const bool wasSwapped = swapped_;
    naturalLayout();
    // Write to a temporary name first: a crash never leaves a torn file
    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp, std::ios::binary);
        if (!o)
        {
            throw std::runtime_error("cannot write checkpoint " + tmp);
        }
        o.write(reinterpret_cast<const char*>(&h), sizeof h);
        for (int i = 0; i < D2Q9::Q; ++i)
        {
            o.write(reinterpret_cast<const char*>(pdf_.src(i)),
                    sizeof(double) * grid_.size());
        }
        o.write(reinterpret_cast<const char*>(disks_.data()),
                sizeof(Disk) * disks_.size());
        const std::int64_t nExtra = static_cast<std::int64_t>(extra.size());
        o.write(reinterpret_cast<const char*>(&nExtra), sizeof nExtra);
        o.write(extra.data(), nExtra);
        if (!o)
        {
            throw std::runtime_error("error writing checkpoint " + tmp);
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        throw std::runtime_error("cannot rename checkpoint to " + path);
    }
    if (wasSwapped)
    {
        permuteLayout(true);
        swapped_ = true;
    }
}


void Simulation::readCheckpoint(const std::string& path,
                                std::string* extra)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw std::runtime_error("cannot open checkpoint " + path);
    }
    CheckpointHeader h{};
    in.read(reinterpret_cast<char*>(&h), sizeof h);
    if (!in || std::memcmp(h.magic, checkpointMagic, 8) != 0)
    {
        throw std::runtime_error(path + " is not an lbmImb checkpoint");
    }
    if
    (
        h.nx != grid_.nx || h.ny != grid_.ny || h.tau != setup_.tau
     || h.Lambda != setup_.Lambda || h.gx != setup_.gx || h.gy != setup_.gy
     || h.collision != (setup_.collision == "TRT" ? 1 : 0)
    )
    {
        throw std::runtime_error
        (
            "checkpoint " + path + " was written by a different setup "
            "(lattice size, tau, Lambda, body force or collision differ)"
        );
    }
    for (int i = 0; i < D2Q9::Q; ++i)
    {
        in.read(reinterpret_cast<char*>(pdf_.src(i)),
                sizeof(double) * grid_.size());
    }
    std::vector<Disk> d(static_cast<std::size_t>(h.nDisks));
    in.read(reinterpret_cast<char*>(d.data()), sizeof(Disk) * d.size());
    std::int64_t nExtra = 0;
    in.read(reinterpret_cast<char*>(&nExtra), sizeof nExtra);
    std::string ex(in && nExtra >= 0 ? static_cast<std::size_t>(nExtra) : 0,
                   '\0');
    in.read(ex.data(), static_cast<std::streamsize>(ex.size()));
    if (!in || nExtra < 0)
    {
        throw std::runtime_error("checkpoint " + path + " is truncated");
    }
    if (extra) { *extra = std::move(ex); }
    setDisks(std::move(d), true);
    step_ = h.step;
    swapped_ = false;
    if (h.swapped && setup_.kernel == Kernel::AA)
    {
        permuteLayout(true);
        swapped_ = true;
    }
}

} // namespace lbm
