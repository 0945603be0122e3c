/*---------------------------------------------------------------------------*\
    Checkpoint.cpp -- binary checkpoint and restart of a Simulation
    (writeCheckpoint, readCheckpoint; format in CheckpointHeader).
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace lbm
{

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
