/*---------------------------------------------------------------------------*\
    RunSetup.hpp -- a case (io/CaseConfig.hpp) turned into lattice units for
    lbm::runCase: the lattice set-up with its drive, the packing of disks
    and the set-up lines of the log.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Simulation.hpp"
#include "io/CaseConfig.hpp"
#include "io/UnitConverter.hpp"

#include <iosfwd>
#include <vector>

namespace lbm
{
namespace run
{

//- Grid, boundaries, tau, collision, kernel and the drive: Zou-He densities
//  rho = 1 +- drho/2, or with x periodic the pressure drop as a body force
//  dP/L on the cells of c.bodyForceOn
LatticeSetup latticeSetup(const CaseConfig& c, const UnitConverter& units);

//- The disks in lattice units (hydrodynamic radius) and the packing's
//  physical measures
struct Packing
{
    std::vector<Disk> disks;
    //- Area of the hydrodynamic disks [m^2]
    double solidArea = 0.0;
    //- Mean particle diameter d [m] (0 without particles)
    double meanDiameter = 0.0;
    //- 1 - solidArea / (lengthX lengthY)
    double porosity = 1.0;
};

Packing packing(const CaseConfig& c, const UnitConverter& units);

//- 1 - sum of the cells' solid fractions / number of cells
double latticePorosity(const Simulation& sim);

//- The lattice line and the drive line of the log
void logSetup(std::ostream& log, const CaseConfig& c, const LatticeSetup& s,
              const Packing& p, double porosityLattice,
              const UnitConverter& units);

} // namespace run
} // namespace lbm
