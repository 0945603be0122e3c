/*---------------------------------------------------------------------------*\
    Diagnostics.cpp -- totals and fluxes of a Simulation's state: macros
    from the populations, total mass, momentum and force, column and link
    fluxes.
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"

#include "collision/equilibrium.hpp"

#include <stdexcept>
#include <string>

namespace lbm
{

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

} // namespace lbm
