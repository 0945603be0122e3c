/*---------------------------------------------------------------------------*\
    Hdf5Writer.hpp -- field and particle output, one HDF5 file per run, with
    an XDMF index so that ParaView opens the fields directly; the lbm layout
    over the series writer of src/io (hdf5Series.hpp).

    Layout (STYLE.md): /step_<NNNNNNNN>/fields/{rho, p, ux, uy, eps, B}
    as [ny][nx] cell data, /step_<NNNNNNNN>/particles/{x, y, d, fx, fy,
    torque}; every dataset has a "units" attribute, every step group a
    "time" attribute, and the run parameters are attributes of "/".
    The .xmf file (rewritten after each write) is a temporal collection of
    2DCoRectMesh grids with Center="Cell" attributes.

    A restarted run continues the series of the interrupted one (the
    second constructor): the frames it keeps stay, the others (written
    after the checkpoint, or the interrupted run's end-of-run frame) are
    deleted, so that a run and its restarts leave the same frames as one
    uninterrupted run.
\*---------------------------------------------------------------------------*/
#pragma once

#include "hdf5Series.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace lbm
{

struct FieldFrame
{
    long step = 0;
    double time = 0.0;
    //- Cell data, x fastest, each nx*ny, with units
    std::vector<std::pair<std::string, std::pair<std::string,
        const std::vector<double>*>>> fields;
    //- Particle data, each N long, with units
    std::vector<std::pair<std::string, std::pair<std::string,
        std::vector<double>>>> particles;
};

class Hdf5Writer
{
    io::Hdf5Series series_;
    int nx_, ny_;
    double h_;
    std::vector<io::Hdf5Series::Step> steps_;
    //- Fields of the last frame written, listed for every frame
    std::vector<std::string> fieldNames_;

    void writeXdmf();

public:
    //- Create (truncate) base.h5 and base.xmf; attributes go on "/"
    Hdf5Writer(const std::string& base, int nx, int ny, double h,
               const std::map<std::string, double>& attributes);

    //- Continue base.h5 (created as above if it does not exist): frames
    //  with keep(step) false are deleted; throws if the lattice differs
    Hdf5Writer(const std::string& base, int nx, int ny, double h,
               const std::map<std::string, double>& attributes,
               const std::function<bool(long)>& keep);

    void write(const FieldFrame& frame);

    const std::string& file() const { return series_.file(); }
};

} // namespace lbm
