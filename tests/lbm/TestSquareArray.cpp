/*---------------------------------------------------------------------------*\
    TestSquareArray.cpp -- the IMB's accuracy on the reference problem:
    creeping flow through periodic square arrays of disks against Sangani &
    Acrivos, Int. J. Multiphase Flow 8 (1982) 193, Table 1
    (src/lbm/analysis/SquareArray.hpp).

    validation  F* within 1 % of the table at d/h = 20, tau = 0.6, c = 0.05
                to 0.3 with the default operator (issue 12's gate);
                and within 0.6 % at d/h = 40, tau = 0.6 and 0.8;
    convergence with Lambda = 3/16 the error falls at second order over
                d/h = 10, 20, 40 (c = 0.3) and the Richardson extrapolate
                is on the table;
    property    Galilean: the same array translating through fluid at rest
                gives the fixed array's F*; a disk wider than half the
                period (c = 0.3, one disk per period) gives the same F* as
                a 2 x 2 supercell of it.
\*---------------------------------------------------------------------------*/
#include "analysis/SquareArray.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

using namespace lbm;

namespace
{

SquareArrayResult arrayAt(double dh, double c, double tau = 0.6)
{
    SquareArraySetup s;
    s.L = static_cast<int>(std::lround(0.5 * dh * std::sqrt(M_PI / c)));
    s.c = c;
    s.lattice.tau = tau;
    const SquareArrayResult r = squareArrayDrag(s);
    EXPECT_TRUE(r.converged) << "c = " << c << ", d/h = " << dh;
    return r;
}

} // namespace

TEST(SquareArray, referenceTableOnlyAtTabulatedFractions)
{
    EXPECT_DOUBLE_EQ(sanganiAcrivosSquare(0.2), 51.53);
    EXPECT_THROW(sanganiAcrivosSquare(0.25), std::invalid_argument);
}

TEST(SquareArray, dragWithinOnePercentAtDh20)
{
    for (double c : {0.05, 0.1, 0.2, 0.3})
    {
        const double err =
            arrayAt(20.0, c).Fstar / sanganiAcrivosSquare(c) - 1.0;
        RecordProperty("err_c" + std::to_string(c), std::to_string(err));
        EXPECT_LT(std::abs(err), 0.01) << "c = " << c;
    }
}

TEST(SquareArray, withinGatesAtDh40)
{
    // Issue 12's gate at d/h = 40: 0.6 % at tau = 0.6 and 0.8 (the dense
    // fractions; c = 0.05 needs a 159^2 lattice, left to squareArrayDrag)
    for (double tau : {0.6, 0.8})
    {
        for (double c : {0.2, 0.3})
        {
            const double err =
                arrayAt(40.0, c, tau).Fstar / sanganiAcrivosSquare(c) - 1.0;
            EXPECT_LT(std::abs(err), 0.006) << "c = " << c << " tau = " << tau;
        }
    }
}

TEST(SquareArray, secondOrderConvergenceToTheTable)
{
    // With Lambda = 3/16 the IMB error is a clean h^2 term: order ~2 over
    // d/h = 10, 20, 40 and the Richardson extrapolate on the table (this
    // checks the reference value and the solver's consistency; the default
    // Lambda trades it for a smaller error at d/h ~ 20, README of
    // validation/squareArray)
    const double c = 0.3;
    auto at = [&](double dh)
    {
        SquareArraySetup s;
        s.L = static_cast<int>(std::lround(0.5 * dh * std::sqrt(M_PI / c)));
        s.c = c;
        s.lattice.tau = 0.6;
        s.lattice.Lambda = 3.0 / 16.0;
        return squareArrayDrag(s).Fstar;
    };
    const double f10 = at(10.0), f20 = at(20.0), f40 = at(40.0);
    // Periods are whole cells, so d/h doubles only to ~1 %
    const double p = std::log2(std::abs(f10 - f20) / std::abs(f20 - f40));
    const double fInf = f40 + (f40 - f20) / 3.0;
    RecordProperty("order", std::to_string(p));
    RecordProperty("extrapolated_err",
                   std::to_string(fInf / sanganiAcrivosSquare(c) - 1.0));
    EXPECT_GT(p, 1.7);
    EXPECT_LT(p, 2.3);
    EXPECT_LT(std::abs(fInf / sanganiAcrivosSquare(c) - 1.0), 0.003);
}

TEST(SquareArray, galileanInvariance)
{
    SquareArraySetup s;
    s.L = 40;
    s.c = 0.2;
    s.lattice.tau = 0.6;
    // Faster passages through the cells: Re 0.5 (both runs alike)
    s.Re = 0.5;
    s.tol = 1e-6;
    const SquareArrayResult fixedRun = squareArrayDrag(s);
    EXPECT_TRUE(fixedRun.converged);
    s.translate = true;
    const SquareArrayResult moving = squareArrayDrag(s);
    EXPECT_TRUE(moving.converged);
    const double fixed = fixedRun.Fstar;
    RecordProperty("moving_over_fixed", std::to_string(moving.Fstar / fixed));
    EXPECT_NEAR(moving.Fstar / fixed, 1.0, 1e-3);
}

TEST(SquareArray, diskWiderThanHalfThePeriod)
{
    // One disk per period against a 2 x 2 supercell of it: c = 0.3 (d =
    // 0.62 L) and c = 0.72 (d = 0.96 L; cells meeting both images of one
    // disk: TestSolidFraction)
    for (auto [L, c] : {std::pair{32, 0.3}, std::pair{20, 0.72}})
    {
        SquareArraySetup s;
        s.L = L;
        s.c = c;
        s.lattice.tau = 0.6;
        const SquareArrayResult one = squareArrayDrag(s);
        s.perSide = 2;
        const SquareArrayResult four = squareArrayDrag(s);
        EXPECT_TRUE(one.converged && four.converged);
        EXPECT_NEAR(four.Fstar / one.Fstar, 1.0, 1e-6) << "c = " << c;
    }
}
