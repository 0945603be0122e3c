// XDMF 3 index of an HDF5 series (xdmfIndex.hpp)
#include "xdmfIndex.hpp"

#include <vector>

#include "atomicOutput.hpp"

#include <iomanip>
#include <sstream>

namespace io
{

namespace
{

std::string dimensions(const std::vector<std::size_t>& dims)
{
    std::string s;
    for (const std::size_t d : dims)
    {
        s += (s.empty() ? "" : " ") + std::to_string(d);
    }
    return s;
}


void hdfItem
(
    std::ostream& os, const std::string& indent,
    const std::vector<std::size_t>& dims, const std::string& source
)
{
    os << indent << "<DataItem Dimensions=\"" << dimensions(dims)
       << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
       << source << "</DataItem>\n";
}


void mesh(std::ostream& os, const XdmfMesh& m, const std::string& source)
{
    if (m.kind == XdmfMesh::Kind::cells2D)
    {
        // Dimensions of a co-rectilinear mesh count nodes, slowest first
        os << "    <Topology TopologyType=\"2DCoRectMesh\" Dimensions=\""
           << m.ny + 1 << " " << m.nx + 1 << "\"/>\n"
           << "    <Geometry GeometryType=\"ORIGIN_DXDY\">\n"
           << "     <DataItem Dimensions=\"2\" Format=\"XML\">0 0</DataItem>\n"
           << "     <DataItem Dimensions=\"2\" Format=\"XML\">" << m.spacing
           << " " << m.spacing << "</DataItem>\n    </Geometry>\n";
        return;
    }
    os << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\""
       << m.nPoints << "\"/>\n    <Geometry GeometryType=\"XY\">\n";
    hdfItem(os, "     ", {m.nPoints, 2}, source + m.coordinates);
    os << "    </Geometry>\n";
}

} // namespace


XdmfMesh XdmfMesh::cells(std::size_t nx, std::size_t ny, double spacing)
{
    XdmfMesh m;
    m.kind = Kind::cells2D;
    m.nx = nx;
    m.ny = ny;
    m.spacing = spacing;
    return m;
}


XdmfMesh XdmfMesh::points(std::size_t n, const std::string& coordinates)
{
    XdmfMesh m;
    m.kind = Kind::points2D;
    m.nPoints = n;
    m.coordinates = coordinates;
    return m;
}


void writeXdmf
(
    const std::string& xmfPath,
    const std::string& h5Name,
    const std::string& collection,
    const std::vector<XdmfFrame>& frames
)
{
    std::ostringstream os;
    os << std::setprecision(17)
       << "<?xml version=\"1.0\" ?>\n"
       << "<Xdmf Version=\"3.0\">\n <Domain>\n"
       << "  <Grid Name=\"" << collection << "\" GridType=\"Collection\" "
          "CollectionType=\"Temporal\">\n";
    for (const XdmfFrame& fr : frames)
    {
        const std::string source = h5Name + ":/" + fr.group + "/";
        const char* center =
            fr.mesh.kind == XdmfMesh::Kind::cells2D ? "Cell" : "Node";
        os << "   <Grid Name=\"" << fr.group << "\" GridType=\"Uniform\">\n"
           << "    <Time Value=\"" << fr.time << "\"/>\n";
        mesh(os, fr.mesh, source);
        for (const XdmfAttribute& a : fr.attributes)
        {
            os << "    <Attribute Name=\"" << a.name << "\"";
            if (!a.type.empty())
            {
                os << " AttributeType=\"" << a.type << "\"";
            }
            os << " Center=\"" << center << "\">\n";
            hdfItem(os, "     ", a.dims, source + a.dataset);
            os << "    </Attribute>\n";
        }
        os << "   </Grid>\n";
    }
    os << "  </Grid>\n </Domain>\n</Xdmf>\n";
    AtomicOutput out(xmfPath);
    out.write(os.str());
    out.commit();
}

} // namespace io
