/*---------------------------------------------------------------------------*\
    TestSupport.hpp -- small helpers shared by the lbm tests: a unique
    temporary directory removed at the end of the test (tests run in
    parallel and by several users, so no fixed names under /tmp), a
    file's bytes and a smooth non-equilibrium initial state.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Simulation.hpp"
#include "collision/equilibrium.hpp"

#include "../common/TempDir.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace lbmTest
{

using TempDir = testSupport::TempDir;

//- The bytes of a file (empty if it cannot be read)
inline std::string fileBytes(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

//- Equilibrium of smooth rho, u waves plus a small non-equilibrium part,
//  so that every term of the collision matters
inline void perturbedState(lbm::Simulation& sim)
{
    const lbm::Grid& g = sim.grid();
    for (int y = 0; y < g.ny; ++y)
    {
        for (int x = 0; x < g.nx; ++x)
        {
            const double rho = 1.0 + 0.005 * std::sin(2 * M_PI * x / g.nx);
            const double ux = 0.02 * std::sin(2 * M_PI * y / g.ny);
            const double uy = 0.01 * std::cos(2 * M_PI * x / g.nx);
            for (int i = 0; i < 9; ++i)
            {
                sim.pdf()(i, g.index(x, y)) =
                    lbm::equilibrium(i, rho, ux, uy)
                  + 1e-4 * std::sin(0.3 * x + 0.7 * y + i);
            }
        }
    }
}

} // namespace lbmTest
