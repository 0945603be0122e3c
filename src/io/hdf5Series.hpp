/*---------------------------------------------------------------------------*\
    hdf5Series.hpp -- a time series in one HDF5 file with its XDMF index
    (C++17, HDF5 C API; hdf5.h stays out of this header)

Description
    Layout: one group per output step, /step_<id> (id zero-padded to
    `digits`), with a "time" attribute; datasets of doubles or ints, each
    with a "units" attribute; the run parameters as attributes of "/".
    The file is opened for each operation and closed after it, so that
    it is complete between steps.  A series can be continued (a restarted
    run): the steps the caller keeps stay, the others are deleted.
    The XDMF index (xdmfIndex.hpp) lists the frames given with addFrame().

SourceFiles
    hdf5Series.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "xdmfIndex.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace io
{

//- An open HDF5 group (or the root of an open file), closed on destruction
class Hdf5Group
{
public:
    //- Owns id; also closes file (>= 0) after it
    explicit Hdf5Group(std::int64_t id, std::int64_t file = -1);
    Hdf5Group(Hdf5Group&& g) noexcept;
    Hdf5Group(const Hdf5Group&) = delete;
    Hdf5Group& operator=(const Hdf5Group&) = delete;
    Hdf5Group& operator=(Hdf5Group&&) = delete;
    ~Hdf5Group();

    //- Scalar, one-dimensional and fixed-length string attributes
    void attribute(const std::string& name, double value);
    void attribute(const std::string& name, const std::vector<double>& v);
    void attribute(const std::string& name, const std::string& value);

    //- Dataset of prod(dims) values, row-major, with a "units" attribute
    void dataset(const std::string& name, const std::vector<std::size_t>& dims,
                 const double* data, const std::string& units);
    void dataset(const std::string& name, const std::vector<std::size_t>& dims,
                 const int* data, const std::string& units);

    //- Create a subgroup
    Hdf5Group group(const std::string& name);

    //- The HDF5 id (hid_t)
    std::int64_t id() const { return id_; }

    //- Hand over the file this object closes (the caller closes it)
    std::int64_t releaseFile();

private:
    std::int64_t id_;
    std::int64_t file_;
};


class Hdf5Series
{
public:
    struct Layout
    {
        //- Name of the XDMF temporal collection
        std::string collection;
        //- Step groups are step_<id> with id zero-padded to this width
        int digits = 8;
        //- "time" as a one-element array rather than a scalar
        bool timeAsArray = false;
    };

    struct Step
    {
        long id;
        double time;
    };

    enum class Mode { create, continueExisting };

    //- create: truncate h5Path; continueExisting: open it (it must exist)
    Hdf5Series(const std::string& h5Path, const std::string& xmfPath,
               const Layout& layout, Mode mode = Mode::create);

    //- The file root, for attributes of "/"
    Hdf5Group root();

    //- A numeric attribute of "/" (throws if absent)
    double rootValue(const std::string& name) const;

    //- Delete the steps with keep(id) false; the kept ones, sorted by id
    std::vector<Step> keepSteps(const std::function<bool(long)>& keep);

    //- Names of the links of a group ("step_00000010/fields"), name order
    std::vector<std::string> names(const std::string& group) const;

    //- Create the step group with its "time" attribute
    Hdf5Group addStep(long id, double time);

    std::string stepName(long id) const;

    //- Append a frame to the index, or replace them all; writeIndex()
    //  rewrites the .xmf
    void addFrame(XdmfFrame frame) { frames_.push_back(std::move(frame)); }
    void setFrames(std::vector<XdmfFrame> frames) { frames_ = std::move(frames); }
    void writeIndex() const;

    std::size_t nFrames() const { return frames_.size(); }
    const std::string& file() const { return h5_; }
    const std::string& indexFile() const { return xmf_; }

private:
    Hdf5Group open(bool writable) const;

    std::string h5_, xmf_;
    Layout layout_;
    std::vector<XdmfFrame> frames_;
};

} // namespace io
