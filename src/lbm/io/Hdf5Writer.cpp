// lbm field and particle output (Hdf5Writer.hpp) over io::Hdf5Series
#include "io/Hdf5Writer.hpp"

#include <fstream>
#include <stdexcept>

namespace lbm
{

namespace
{

io::Hdf5Series::Layout layout()
{
    io::Hdf5Series::Layout l;
    l.collection = "fields";
    l.digits = 8;
    l.timeAsArray = false;
    return l;
}


//- A new series with the run parameters and the lattice as attributes of "/"
io::Hdf5Series create(const std::string& base, int nx, int ny,
                      const std::map<std::string, double>& attributes)
{
    io::Hdf5Series s(base + ".h5", base + ".xmf", layout());
    io::Hdf5Group root = s.root();
    for (const auto& [k, v] : attributes)
    {
        root.attribute(k, v);
    }
    // The lattice, checked when a restarted run continues the file
    root.attribute("nx", double(nx));
    root.attribute("ny", double(ny));
    return s;
}

} // namespace


Hdf5Writer::Hdf5Writer(const std::string& base, int nx, int ny, double h,
                       const std::map<std::string, double>& attributes)
:
    series_(create(base, nx, ny, attributes)),
    nx_(nx),
    ny_(ny),
    h_(h)
{}


Hdf5Writer::Hdf5Writer(const std::string& base, int nx, int ny, double h,
                       const std::map<std::string, double>& attributes,
                       const std::function<bool(long)>& keep)
:
    series_
    (
        // Nothing to continue: a new file
        std::ifstream(base + ".h5")
      ? io::Hdf5Series(base + ".h5", base + ".xmf", layout(),
                       io::Hdf5Series::Mode::continueExisting)
      : create(base, nx, ny, attributes)
    ),
    nx_(nx),
    ny_(ny),
    h_(h)
{
    if (series_.rootValue("nx") != nx || series_.rootValue("ny") != ny)
    {
        throw std::runtime_error(file() + " was written for another lattice");
    }
    steps_ = series_.keepSteps(keep);
    if (!steps_.empty())
    {
        fieldNames_ =
            series_.names(series_.stepName(steps_.front().id) + "/fields");
    }
    writeXdmf();
}


void Hdf5Writer::write(const FieldFrame& fr)
{
    fieldNames_.clear();
    {
        io::Hdf5Group g = series_.addStep(fr.step, fr.time);
        io::Hdf5Group gf = g.group("fields");
        for (const auto& [name, uv] : fr.fields)
        {
            if (uv.second->size() != std::size_t(nx_) * ny_)
            {
                throw std::runtime_error("HDF5: field size mismatch " + name);
            }
            gf.dataset(name, {std::size_t(ny_), std::size_t(nx_)},
                       uv.second->data(), uv.first);
            fieldNames_.push_back(name);
        }
        io::Hdf5Group gp = g.group("particles");
        for (const auto& [name, uv] : fr.particles)
        {
            gp.dataset(name, {uv.second.size()}, uv.second.data(), uv.first);
        }
    }
    steps_.push_back({fr.step, fr.time});
    writeXdmf();
}


void Hdf5Writer::writeXdmf()
{
    std::vector<io::XdmfFrame> frames;
    for (const io::Hdf5Series::Step& s : steps_)
    {
        io::XdmfFrame f;
        f.group = series_.stepName(s.id);
        f.time = s.time;
        f.mesh = io::XdmfMesh::cells(std::size_t(nx_), std::size_t(ny_), h_);
        for (const std::string& n : fieldNames_)
        {
            f.attributes.push_back(
                {n, "fields/" + n, {std::size_t(ny_), std::size_t(nx_)}, ""});
        }
        frames.push_back(std::move(f));
    }
    series_.setFrames(std::move(frames));
    series_.writeIndex();
}

} // namespace lbm
