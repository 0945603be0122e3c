/*---------------------------------------------------------------------------*\
Class
    dem::Hdf5Writer, writeCsvSnapshot()

Description
    Particle output.
    - CSV snapshot: one file per call, complete or absent (written through
      io::AtomicOutput), header
      "id,x,y,d,vx,vy,omega,fx,fy,torque" (SI units), readable by
      dem::readCsv (columns x, y, d) and by the LBM solver.
    - HDF5 + XDMF (io::Hdf5Series): one HDF5 file, one group per output
      step (/step_000000, ...) with datasets x (N x 2, m), v (N x 3, m/s, z = 0
      so XDMF sees a vector), omega (N, rad/s), d (N, m), f (N x 3, N),
      material (N); each dataset has a "units" attribute, each group a
      "time" attribute and / carries the run parameters (depth, domain,
      periodicity).  The XDMF file (rewritten at every step, a temporal
      collection of Polyvertex grids) opens in ParaView; to see disks
      apply Glyph (type 2D Glyph, circle, filled) scaled by "d" (scale
      factor 1), or Point Gaussian with radius from "d".

SourceFiles
    Output.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "Simulation.hpp"
#include "io/CaseInput.hpp"
#include "hdf5Series.hpp"

#include <string>
#include <vector>

namespace dem
{

//- Write one CSV snapshot of the particle state
void writeCsvSnapshot(const std::string& file, const Simulation& sim);


//- True if the library was built with HDF5 (always, since HDF5 is required)
bool haveHdf5();


class Hdf5Writer
{
public:
    //- Create (truncate) file.h5 and file.xmf from a stem "dir/name"
    explicit Hdf5Writer(const std::string& stem);
    ~Hdf5Writer();
    Hdf5Writer(const Hdf5Writer&) = delete;
    Hdf5Writer& operator=(const Hdf5Writer&) = delete;

    //- Append the current state as a new step
    void write(const Simulation& sim);

    int nSteps() const { return static_cast<int>(series_.nFrames()); }
    const std::string& h5File() const { return series_.file(); }
    const std::string& xdmfFile() const { return series_.indexFile(); }

private:
    io::Hdf5Series series_;
};


//- Run a case to its endTime, writing output every output.interval (and
//  at start and end): CSV snapshots <dir>/particles_<k>.csv and/or
//  <dir>/particles.h5 + .xmf.  Returns the number of outputs written.
int runCase(CaseInput& c);

} // namespace dem
