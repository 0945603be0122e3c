/*---------------------------------------------------------------------------*\
    SquareArray.hpp -- creeping flow through a periodic square array of
    fixed (or uniformly translating) disks, the reference problem of the
    IMB's accuracy.

    Periodic x and y, one disk per L x L period (or n x n disks in a
    supercell), body force g on the mixture (every cell: the analogue of
    the mean pressure gradient, so the disks carry g A at steady state).
    Result: the dimensionless drag F* = F / (mu U) of Sangani & Acrivos,
    Int. J. Multiphase Flow 8 (1982) 193, Table 1, with F the force on one
    disk per unit length and U the superficial velocity relative to the
    disks: the exact discrete mass flux (the same through every plane at
    steady state, linkFlux; lbmImb2D's outlet velocity).  FstarGap is F*
    from Guo's half-force velocity on the fluid column midway between
    disks, an independent measure of U (compared in
    validation/squareArray/README.md).

    Galilean check: with translate = true the disks move at -W through
    the lattice (positions advanced every step, solid fractions
    recomputed), W chosen so that the fluid is on average at rest; the
    relative flow is the fixed-array one, time-averaged over whole cell
    passages.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Simulation.hpp"

#include <string>

namespace lbm
{

struct SquareArraySetup
{
    //- Cells per period and disks per side of the box (supercell)
    int L = 40;
    int perSide = 1;
    //- Solid fraction pi a^2 / L^2
    double c = 0.2;
    //- Reynolds number U d / nu of the superficial velocity (creeping)
    double Re = 0.05;
    //- Lattice parameters (tau, collision, Lambda, kernel); grid, boundaries
    //  and body force are set here
    LatticeSetup lattice;
    //- Disks translate at -W instead of being fixed
    bool translate = false;
    //- Steady when F* changes by less than tol over one check interval
    double tol = 1e-7;
    long maxSteps = 2000000;
};

struct SquareArrayResult
{
    double Fstar = 0.0;
    //- F* from Guo's velocity on the mid-gap column (fixed arrays)
    double FstarGap = 0.0;
    //- Superficial velocity (lattice units) and disk diameter in cells
    double U = 0.0;
    double dCells = 0.0;
    long steps = 0;
    bool converged = false;
};

//- F* of Sangani & Acrivos (1982) Table 1, square arrays, at the solid
//  fractions it lists (0.05, 0.1, 0.2, 0.3); throws for others
double sanganiAcrivosSquare(double c);

//- Run to steady state and return F*
SquareArrayResult squareArrayDrag(const SquareArraySetup& s);

} // namespace lbm
