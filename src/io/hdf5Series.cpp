// A time series in one HDF5 file (hdf5Series.hpp), HDF5 C API (1.10)
#include "hdf5Series.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <type_traits>

static_assert(std::is_same<hid_t, std::int64_t>::value,
              "Hdf5Group keeps HDF5 ids as int64_t");

namespace io
{

namespace
{

void check(herr_t e, const std::string& what)
{
    if (e < 0)
    {
        throw std::runtime_error("HDF5 error: " + what);
    }
}


void attribute(hid_t obj, const std::string& name, hid_t type, hid_t space,
               const void* data)
{
    const hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT,
                               H5P_DEFAULT);
    if (a < 0)
    {
        H5Sclose(space);
        throw std::runtime_error("HDF5: cannot create attribute " + name);
    }
    const herr_t e = H5Awrite(a, type, data);
    H5Aclose(a);
    H5Sclose(space);
    check(e, name);
}


void dataset(hid_t group, const std::string& name,
             const std::vector<std::size_t>& dims, hid_t type,
             const void* data, const std::string& units)
{
    const std::vector<hsize_t> hdims(dims.begin(), dims.end());
    hsize_t count = 1;
    for (const hsize_t d : hdims) { count *= d; }
    const hid_t space = H5Screate_simple(int(hdims.size()), hdims.data(),
                                         nullptr);
    const hid_t d = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
    H5Sclose(space);
    if (d < 0)
    {
        throw std::runtime_error("HDF5: cannot create dataset " + name);
    }
    const herr_t e = count > 0
        ? H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
    Hdf5Group ds(d);
    check(e, name);
    ds.attribute("units", units);
}


double readValue(hid_t obj, const char* name, const std::string& where)
{
    double v = 0.0;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    const bool ok = a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0;
    if (a >= 0) { H5Aclose(a); }
    if (!ok)
    {
        throw std::runtime_error("HDF5: no attribute " + std::string(name)
            + " on " + where);
    }
    return v;
}


std::vector<std::string> linkNames(hid_t g)
{
    H5G_info_t info;
    check(H5Gget_info(g, &info), "group info");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i)
    {
        const ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME,
            H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        check(herr_t(len), "link name");
        std::string n(static_cast<std::size_t>(len) + 1, '\0');
        H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, n.data(),
                           n.size(), H5P_DEFAULT);
        n.resize(static_cast<std::size_t>(len));
        names.push_back(n);
    }
    return names;
}


std::string baseName(const std::string& path)
{
    const auto s = path.find_last_of('/');
    return s == std::string::npos ? path : path.substr(s + 1);
}

} // namespace


// * * * * * * * * * * * * * * * * Hdf5Group * * * * * * * * * * * * * * * //

Hdf5Group::Hdf5Group(std::int64_t id, std::int64_t file)
:
    id_(id),
    file_(file)
{}


Hdf5Group::Hdf5Group(Hdf5Group&& g) noexcept
:
    id_(g.id_),
    file_(g.file_)
{
    g.id_ = -1;
    g.file_ = -1;
}


std::int64_t Hdf5Group::releaseFile()
{
    const std::int64_t f = file_;
    if (id_ == file_)
    {
        id_ = -1;
    }
    file_ = -1;
    return f;
}


Hdf5Group::~Hdf5Group()
{
    if (id_ >= 0 && id_ != file_)
    {
        H5Oclose(id_);
    }
    if (file_ >= 0)
    {
        H5Fclose(file_);
    }
}


void Hdf5Group::attribute(const std::string& name, double value)
{
    io::attribute(id_, name, H5T_NATIVE_DOUBLE, H5Screate(H5S_SCALAR),
                  &value);
}


void Hdf5Group::attribute(const std::string& name,
                          const std::vector<double>& v)
{
    const hsize_t n = v.size();
    io::attribute(id_, name, H5T_NATIVE_DOUBLE,
                  H5Screate_simple(1, &n, nullptr), v.data());
}


void Hdf5Group::attribute(const std::string& name, const std::string& value)
{
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() + 1);
    try
    {
        io::attribute(id_, name, type, H5Screate(H5S_SCALAR), value.c_str());
    }
    catch (...)
    {
        H5Tclose(type);
        throw;
    }
    H5Tclose(type);
}


void Hdf5Group::dataset(const std::string& name,
                        const std::vector<std::size_t>& dims,
                        const double* data, const std::string& units)
{
    io::dataset(id_, name, dims, H5T_NATIVE_DOUBLE, data, units);
}


void Hdf5Group::dataset(const std::string& name,
                        const std::vector<std::size_t>& dims,
                        const int* data, const std::string& units)
{
    io::dataset(id_, name, dims, H5T_NATIVE_INT, data, units);
}


Hdf5Group Hdf5Group::group(const std::string& name)
{
    const hid_t g = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT);
    if (g < 0)
    {
        throw std::runtime_error("HDF5: cannot create group " + name);
    }
    return Hdf5Group(g);
}


// * * * * * * * * * * * * * * * * Hdf5Series * * * * * * * * * * * * * * * //

Hdf5Series::Hdf5Series(const std::string& h5Path, const std::string& xmfPath,
                       const Layout& layout, Mode mode)
:
    h5_(h5Path),
    xmf_(xmfPath),
    layout_(layout)
{
    if (mode == Mode::continueExisting)
    {
        open(true);
        return;
    }
    const hid_t f = H5Fcreate(h5_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT,
                              H5P_DEFAULT);
    if (f < 0)
    {
        throw std::runtime_error("HDF5: cannot create '" + h5_ + "'");
    }
    H5Fclose(f);
}


Hdf5Group Hdf5Series::open(bool writable) const
{
    const hid_t f = H5Fopen(h5_.c_str(),
                            writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY,
                            H5P_DEFAULT);
    if (f < 0)
    {
        throw std::runtime_error("HDF5: cannot open '" + h5_ + "'");
    }
    return Hdf5Group(f, f);
}


Hdf5Group Hdf5Series::root()
{
    return open(true);
}


double Hdf5Series::rootValue(const std::string& name) const
{
    const Hdf5Group f = open(false);
    return readValue(f.id(), name.c_str(), h5_);
}


std::vector<Hdf5Series::Step>
Hdf5Series::keepSteps(const std::function<bool(long)>& keep)
{
    const Hdf5Group file = open(true);
    const hid_t f = file.id();
    std::vector<Step> kept;
    for (const std::string& name : linkNames(f))
    {
        if (name.rfind("step_", 0) != 0)
        {
            continue;
        }
        const long id = std::strtol(name.c_str() + 5, nullptr, 10);
        if (!keep(id))
        {
            check(H5Ldelete(f, name.c_str(), H5P_DEFAULT), name);
            continue;
        }
        const Hdf5Group g(H5Gopen2(f, name.c_str(), H5P_DEFAULT));
        kept.push_back({id, readValue(g.id(), "time", name)});
    }
    std::sort(kept.begin(), kept.end(),
              [](const Step& a, const Step& b) { return a.id < b.id; });
    return kept;
}


std::vector<std::string> Hdf5Series::names(const std::string& group) const
{
    const Hdf5Group file = open(false);
    const hid_t g = H5Gopen2(file.id(), group.c_str(), H5P_DEFAULT);
    if (g < 0)
    {
        throw std::runtime_error("HDF5: no group " + group + " in " + h5_);
    }
    const Hdf5Group gg(g);
    return linkNames(g);
}


std::string Hdf5Series::stepName(long id) const
{
    char buf[48];
    std::snprintf(buf, sizeof buf, "step_%0*ld", layout_.digits, id);
    return buf;
}


Hdf5Group Hdf5Series::addStep(long id, double time)
{
    Hdf5Group f = open(true);
    const std::string name = stepName(id);
    const hid_t g = H5Gcreate2(f.id(), name.c_str(), H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0)
    {
        throw std::runtime_error("HDF5: cannot create group " + name);
    }
    Hdf5Group step(g, f.releaseFile());
    if (layout_.timeAsArray)
    {
        step.attribute("time", std::vector<double>{time});
    }
    else
    {
        step.attribute("time", time);
    }
    return step;
}


void Hdf5Series::writeIndex() const
{
    writeXdmf(xmf_, baseName(h5_), layout_.collection, frames_);
}

} // namespace io
