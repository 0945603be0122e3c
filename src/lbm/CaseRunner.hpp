/*---------------------------------------------------------------------------*\
    CaseRunner.hpp -- runs a validated case (io/CaseConfig.hpp) in physical
    units: chooses tau and dt (io/UnitConverter.hpp), builds the lattice and
    disks, steps to steady state with progress lines, and writes

      <output>/timeSeries.csv    step, time, total force, inlet/outlet
                                 velocity, relative change
      <output>/particles.csv     the packing used (x, y, d, u, v, omega)
      <output>/particleForces.csv  per particle force and torque (final)
      <output>/summary.json      machine-readable final state (below)
      <output>/fields.h5 + .xmf  rho, p, ux, uy, eps, B and particles
      <output>/checkpoint.bin    complete state (every checkpointInterval
                                 steps and at the end) for run.restartFrom

    A run restarted from a checkpoint of step S continues the time series
    and the HDF5/XDMF series in the same output directory: rows and frames
    the interrupted run wrote after S (and its end-of-run frame) are
    removed first, so that the outputs equal an uninterrupted run's.  The
    time series is flushed and fsynced before every checkpoint; on restart
    it keeps its header and its rows up to and including S, and drops
    later rows, malformed lines and a partial last line (run/TimeSeries).
    The checkpoint records what it belongs to (run/RunRestart.hpp: the
    lattice set-up, the case's physical scales and every disk); a restart
    from another case's checkpoint, a corrupt or truncated one, or one at
    or past run.maxSteps is refused (CaseError naming the file, what
    differs and both values) before any output is opened.

    Forces are per unit depth [N/m].  particleForce is the sum of Eq. 17.
    totalForce is the total hydrodynamic force on the packing as the seed
    defines it (Eq. 19-20, A dP at steady state): with a pressure inlet
    and outlet it is particleForce; with x periodic the drop is imposed as
    a body force dP/L, by default on every cell (mixture: like the mean
    pressure gradient it replaces, so again totalForce = particleForce);
    with bodyForceOn fluid it acts on the fluid only (Eq. 14, 1 - B) and
    does not push on the solid area: totalForce = particleForce +
    pressureForce there.
    pressureForce = N V_p dP/L with V_p = pi d_h^2 / 4 (d_h = hydrodynamic
    diameter), dragForce = totalForce - pressureForce (seed Eq. 1 and 22).
    Velocities: inletVelocity is the mass flux through the first node
    column over rho H (the seed's "average horizontal inlet velocity" at
    the reference density; superficial since that column is pure fluid),
    outletVelocity the exact mass flux into the last column over rho H
    (Simulation::linkFlux: equal to the inlet's at steady state; a node's
    own momentum is not the flux where a wake crosses), meanVelocity =
    total x
    momentum / (rho L H).  Reynolds
    numbers use the mean particle diameter d: superficial U d / nu and
    interstitial (U / porosity) d / nu.

    A NaN or non-finite total stops the run, naming step and cell, after
    writing the fields of the last good check.  The largest velocity is
    checked at every check against maxMach (a warning, once, naming the
    step; the user's velocityEstimate only sets dt beforehand).
\*---------------------------------------------------------------------------*/
#pragma once

#include "io/CaseConfig.hpp"
#include "io/UnitConverter.hpp"

#include <iosfwd>
#include <string>

namespace lbm
{

struct RunResult
{
    std::string status;   // "steady", "maxSteps", "diverged"
    long steps = 0;
    double totalForce = 0.0;
    double AdP = 0.0;
    std::string summaryFile;
};

//- Run a case; progress and chosen parameters go to log
RunResult runCase(const CaseConfig& c, std::ostream& log);

//- The physical inputs of the unit conversion, from a case
PhysicalInput physicalInput(const CaseConfig& c);

class Simulation;

//- Index of the first cell (x fastest) whose stored density or velocity
//  is not finite, or -1
long firstNonFiniteCell(const Simulation& sim);

//- Largest |u| of the stored velocities (lattice units)
double maxSpeed(const Simulation& sim);

} // namespace lbm
