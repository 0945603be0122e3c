/*---------------------------------------------------------------------------*\
    xdmfIndex.hpp -- the XDMF 3 index of an HDF5 series (C++17)

Description
    A temporal collection of uniform grids, one per step group of the HDF5
    file, so that ParaView opens the series directly.  Two meshes:
    - 2D co-rectilinear cells (2DCoRectMesh, origin 0 0, spacing h), with
      Center="Cell" attributes of [ny][nx] datasets;
    - 2D point sets (Polyvertex, XY coordinates from an N x 2 dataset),
      with Center="Node" attributes.
    The index is rewritten whole, atomically (atomicOutput.hpp), so that a
    reader never sees a half-written one.

SourceFiles
    xdmfIndex.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace io
{

//- One attribute: a dataset of the step group ("fields/rho", "v")
struct XdmfAttribute
{
    std::string name;
    std::string dataset;
    std::vector<std::size_t> dims;
    //- "Scalar", "Vector", ... or empty to leave the type to the reader
    std::string type;
};


//- The mesh of one frame
struct XdmfMesh
{
    enum class Kind { cells2D, points2D };

    Kind kind = Kind::cells2D;
    //- cells2D: cells per direction and spacing
    std::size_t nx = 0, ny = 0;
    double spacing = 1.0;
    //- points2D: number of points and their N x 2 coordinate dataset
    std::size_t nPoints = 0;
    std::string coordinates;

    static XdmfMesh cells(std::size_t nx, std::size_t ny, double spacing);
    static XdmfMesh points(std::size_t n, const std::string& coordinates);
};


//- One frame: a step group of the HDF5 file at a time
struct XdmfFrame
{
    std::string group;
    double time = 0.0;
    XdmfMesh mesh;
    std::vector<XdmfAttribute> attributes;
};


//- Write the temporal collection `collection` of `frames` to xmfPath; the
//  datasets are referred to as <h5Name>:/<group>/<dataset>
void writeXdmf
(
    const std::string& xmfPath,
    const std::string& h5Name,
    const std::string& collection,
    const std::vector<XdmfFrame>& frames
);

} // namespace io
