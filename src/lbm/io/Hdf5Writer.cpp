// HDF5 + XDMF output (Hdf5Writer.hpp), HDF5 C API (Debian 1.10)
#include "io/Hdf5Writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace lbm
{

namespace
{

void check(herr_t e, const char* what)
{
    if (e < 0)
    {
        throw std::runtime_error(std::string("HDF5 error: ") + what);
    }
}

void stringAttribute(hid_t obj, const char* name, const std::string& value)
{
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT,
                               H5P_DEFAULT);
    check(H5Awrite(a, type, value.c_str()), name);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
}

void doubleAttribute(hid_t obj, const char* name, double value)
{
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space,
                               H5P_DEFAULT, H5P_DEFAULT);
    check(H5Awrite(a, H5T_NATIVE_DOUBLE, &value), name);
    H5Aclose(a);
    H5Sclose(space);
}

void dataset(hid_t group, const std::string& name, int rank,
             const hsize_t* dims, const double* data,
             const std::string& units)
{
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t d = H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space,
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0)
    {
        throw std::runtime_error("HDF5: cannot create dataset " + name);
    }
    check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                   data), name.c_str());
    stringAttribute(d, "units", units);
    H5Dclose(d);
    H5Sclose(space);
}

std::string stepName(long step)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "step_%08ld", step);
    return buf;
}

double readDoubleAttribute(hid_t obj, const char* name,
                           const std::string& where)
{
    double v = 0.0;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    if (a < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0)
    {
        throw std::runtime_error("HDF5: no attribute " + std::string(name)
            + " on " + where);
    }
    H5Aclose(a);
    return v;
}

//- Names of the links of a group, in name order
std::vector<std::string> linkNames(hid_t g)
{
    H5G_info_t info;
    check(H5Gget_info(g, &info), "group info");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i)
    {
        const ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME,
            H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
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


Hdf5Writer::Hdf5Writer(const std::string& base, int nx, int ny, double h,
                       const std::map<std::string, double>& attributes)
:
    h5_(base + ".h5"),
    xmf_(base + ".xmf"),
    nx_(nx),
    ny_(ny),
    h_(h)
{
    const hid_t f = H5Fcreate(h5_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT,
                              H5P_DEFAULT);
    if (f < 0)
    {
        throw std::runtime_error("cannot create " + h5_);
    }
    for (const auto& [k, v] : attributes)
    {
        doubleAttribute(f, k.c_str(), v);
    }
    // The lattice, checked when a restarted run continues the file
    doubleAttribute(f, "nx", nx);
    doubleAttribute(f, "ny", ny);
    H5Fclose(f);
}


Hdf5Writer::Hdf5Writer(const std::string& base, int nx, int ny, double h,
                       const std::map<std::string, double>& attributes,
                       const std::function<bool(long)>& keep)
:
    Hdf5Writer
    (
        // Nothing to continue: a new file
        std::ifstream(base + ".h5") ? Hdf5Writer(base, nx, ny, h)
            : Hdf5Writer(base, nx, ny, h, attributes)
    )
{
    const hid_t f = H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0)
    {
        throw std::runtime_error("cannot open " + h5_ + " to continue it");
    }
    if
    (
        readDoubleAttribute(f, "nx", h5_) != nx
     || readDoubleAttribute(f, "ny", h5_) != ny
    )
    {
        H5Fclose(f);
        throw std::runtime_error(h5_ + " was written for another lattice");
    }
    for (const std::string& name : linkNames(f))
    {
        if (name.rfind("step_", 0) != 0)
        {
            continue;
        }
        const long step = std::strtol(name.c_str() + 5, nullptr, 10);
        if (!keep(step))
        {
            check(H5Ldelete(f, name.c_str(), H5P_DEFAULT), name.c_str());
            continue;
        }
        const hid_t g = H5Gopen2(f, name.c_str(), H5P_DEFAULT);
        steps_.emplace_back(step, readDoubleAttribute(g, "time", name));
        if (fieldNames_.empty())
        {
            const hid_t gf = H5Gopen2(g, "fields", H5P_DEFAULT);
            fieldNames_ = linkNames(gf);
            H5Gclose(gf);
        }
        H5Gclose(g);
    }
    H5Fclose(f);
    std::sort(steps_.begin(), steps_.end());
    writeXdmf();
}


Hdf5Writer::Hdf5Writer(const std::string& base, int nx, int ny, double h)
:
    h5_(base + ".h5"),
    xmf_(base + ".xmf"),
    nx_(nx),
    ny_(ny),
    h_(h)
{}


void Hdf5Writer::write(const FieldFrame& frame)
{
    const hid_t f = H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0)
    {
        throw std::runtime_error("cannot open " + h5_);
    }
    const std::string sg = "/" + stepName(frame.step);
    const hid_t g = H5Gcreate2(f, sg.c_str(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT);
    doubleAttribute(g, "time", frame.time);
    const hid_t gf = H5Gcreate2(g, "fields", H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT);
    const hsize_t dims[2] = {hsize_t(ny_), hsize_t(nx_)};
    fieldNames_.clear();
    for (const auto& [name, uv] : frame.fields)
    {
        if (uv.second->size() != std::size_t(nx_) * ny_)
        {
            throw std::runtime_error("HDF5: field size mismatch " + name);
        }
        dataset(gf, name, 2, dims, uv.second->data(), uv.first);
        fieldNames_.push_back(name);
    }
    H5Gclose(gf);
    const hid_t gp = H5Gcreate2(g, "particles", H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT);
    for (const auto& [name, uv] : frame.particles)
    {
        const hsize_t n[1] = {hsize_t(uv.second.size())};
        dataset(gp, name, 1, n, uv.second.data(), uv.first);
    }
    H5Gclose(gp);
    H5Gclose(g);
    H5Fclose(f);
    steps_.emplace_back(frame.step, frame.time);
    writeXdmf();
}


void Hdf5Writer::writeXdmf() const
{
    std::ofstream x(xmf_);
    const std::string file = baseName(h5_);
    x << "<?xml version=\"1.0\" ?>\n"
      << "<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"fields\" GridType=\"Collection\" "
         "CollectionType=\"Temporal\">\n";
    for (const auto& [step, time] : steps_)
    {
        const std::string sg = stepName(step);
        x << "   <Grid Name=\"" << sg << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << time << "\"/>\n"
          << "    <Topology TopologyType=\"2DCoRectMesh\" Dimensions=\""
          << ny_ + 1 << " " << nx_ + 1 << "\"/>\n"
          << "    <Geometry GeometryType=\"ORIGIN_DXDY\">\n"
          << "     <DataItem Dimensions=\"2\" Format=\"XML\">0 0</DataItem>\n"
          << "     <DataItem Dimensions=\"2\" Format=\"XML\">" << h_ << " "
          << h_ << "</DataItem>\n    </Geometry>\n";
        for (const std::string& n : fieldNames_)
        {
            x << "    <Attribute Name=\"" << n << "\" Center=\"Cell\">\n"
              << "     <DataItem Dimensions=\"" << ny_ << " " << nx_
              << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
              << file << ":/" << sg << "/fields/" << n << "</DataItem>\n"
              << "    </Attribute>\n";
        }
        x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
}

} // namespace lbm
