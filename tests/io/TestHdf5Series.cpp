/*---------------------------------------------------------------------------*\
    TestHdf5Series.cpp -- io::Hdf5Series and its XDMF index alone: create,
    append steps, continue and drop the steps after a checkpoint, the
    "time", "units" and root attributes, the frames the index lists.
\*---------------------------------------------------------------------------*/

#include "hdf5Series.hpp"
#include "../common/TempDir.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{

using testSupport::TempDir;


std::string slurp(const std::string& file)
{
    std::ifstream is(file);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}


io::Hdf5Series::Layout cellLayout()
{
    io::Hdf5Series::Layout l;
    l.collection = "fields";
    l.digits = 4;
    return l;
}


//- The index entry of a step with the 3 x 2 cell field "rho"
io::XdmfFrame cellFrame(const io::Hdf5Series& s, long id, double time)
{
    io::XdmfFrame f;
    f.group = s.stepName(id);
    f.time = time;
    f.mesh = io::XdmfMesh::cells(3, 2, 0.5);
    f.attributes = {{"rho", "fields/rho", {2, 3}, ""}};
    return f;
}


//- Step id with the field, indexed
void addCellStep(io::Hdf5Series& s, long id, double time)
{
    const std::vector<double> rho{1, 2, 3, 4, 5, 6};
    {
        io::Hdf5Group g = s.addStep(id, time);
        g.group("fields").dataset("rho", {2, 3}, rho.data(), "kg/m^3");
    }
    s.addFrame(cellFrame(s, id, time));
    s.writeIndex();
}


//- Attribute `name` of the object at `path` as doubles, and its rank
std::pair<std::vector<double>, int>
readAttribute(const std::string& file, const std::string& path,
              const std::string& name)
{
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t o = H5Oopen(f, path.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(o, name.c_str(), H5P_DEFAULT);
    const hid_t sp = H5Aget_space(a);
    std::vector<double> v(std::size_t(H5Sget_simple_extent_npoints(sp)));
    const int rank = H5Sget_simple_extent_ndims(sp);
    H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
    H5Sclose(sp);
    H5Aclose(a);
    H5Oclose(o);
    H5Fclose(f);
    return {v, rank};
}


std::string readString(const std::string& file, const std::string& path,
                       const std::string& name)
{
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t o = H5Oopen(f, path.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(o, name.c_str(), H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    std::string s(H5Tget_size(t), '\0');
    H5Aread(a, t, s.data());
    H5Tclose(t);
    H5Aclose(a);
    H5Oclose(o);
    H5Fclose(f);
    return s.c_str();
}


bool exists(const std::string& file, const std::string& path)
{
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const bool e = H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0;
    H5Fclose(f);
    return e;
}

} // namespace


TEST(Hdf5Series, createAppendTwoStepsWithAttributes)
{
    const TempDir tmp;
    io::Hdf5Series s(tmp / "run.h5", tmp / "run.xmf", cellLayout());
    {
        io::Hdf5Group root = s.root();
        root.attribute("tau", 0.8);
        root.attribute("domainMax", std::vector<double>{2.0, 1.0});
        root.attribute("software", std::string("test"));
    }
    addCellStep(s, 0, 0.0);
    addCellStep(s, 10, 0.25);
    EXPECT_EQ(s.nFrames(), 2u);

    const std::string h5 = tmp / "run.h5";
    EXPECT_EQ(readAttribute(h5, "/", "tau").first, std::vector<double>{0.8});
    EXPECT_EQ(readAttribute(h5, "/", "tau").second, 0);
    EXPECT_EQ(readAttribute(h5, "/", "domainMax").first,
              (std::vector<double>{2.0, 1.0}));
    EXPECT_EQ(readString(h5, "/", "software"), "test");
    EXPECT_DOUBLE_EQ(s.rootValue("tau"), 0.8);
    EXPECT_EQ(readAttribute(h5, "/step_0010", "time").first,
              std::vector<double>{0.25});
    EXPECT_EQ(readString(h5, "/step_0010/fields/rho", "units"), "kg/m^3");
    EXPECT_EQ(s.names("step_0000/fields"), std::vector<std::string>{"rho"});

    const std::string xmf = slurp(tmp / "run.xmf");
    EXPECT_NE(xmf.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(xmf.find("2DCoRectMesh\" Dimensions=\"3 4\""),
              std::string::npos);
    EXPECT_NE(xmf.find("run.h5:/step_0000/fields/rho"), std::string::npos);
    EXPECT_NE(xmf.find("run.h5:/step_0010/fields/rho"), std::string::npos);
    EXPECT_NE(xmf.find("<Time Value=\"0.25\"/>"), std::string::npos);
    EXPECT_NE(xmf.find("Center=\"Cell\""), std::string::npos);
    // Written through a temporary file renamed over the index
    int files = 0;
    for (const auto& e : fs::directory_iterator(tmp.path()))
    {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 2);
}


TEST(Hdf5Series, continueDropsStepsAfterCheckpoint)
{
    const TempDir tmp;
    const std::string h5 = tmp / "run.h5";
    {
        io::Hdf5Series s(h5, tmp / "run.xmf", cellLayout());
        s.root().attribute("nx", 3.0);
        addCellStep(s, 0, 0.0);
        addCellStep(s, 10, 0.25);
        addCellStep(s, 20, 0.5);
    }
    io::Hdf5Series s(h5, tmp / "run.xmf", cellLayout(),
                     io::Hdf5Series::Mode::continueExisting);
    EXPECT_DOUBLE_EQ(s.rootValue("nx"), 3.0);
    const auto kept = s.keepSteps([](long id) { return id <= 10; });
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_EQ(kept[0].id, 0);
    EXPECT_EQ(kept[1].id, 10);
    EXPECT_DOUBLE_EQ(kept[1].time, 0.25);
    EXPECT_TRUE(exists(h5, "/step_0010"));
    EXPECT_FALSE(exists(h5, "/step_0020"));
    for (const auto& k : kept)
    {
        s.addFrame(cellFrame(s, k.id, k.time));
    }
    addCellStep(s, 30, 0.75);
    EXPECT_TRUE(exists(h5, "/step_0030/fields/rho"));
    const std::string xmf = slurp(tmp / "run.xmf");
    EXPECT_NE(xmf.find("run.h5:/step_0000/"), std::string::npos);
    EXPECT_NE(xmf.find("run.h5:/step_0010/"), std::string::npos);
    EXPECT_NE(xmf.find("run.h5:/step_0030/"), std::string::npos);
    EXPECT_EQ(xmf.find("step_0020"), std::string::npos);
}


TEST(Hdf5Series, pointSetsWithArrayTime)
{
    const TempDir tmp;
    io::Hdf5Series::Layout l;
    l.collection = "particles";
    l.digits = 6;
    l.timeAsArray = true;
    io::Hdf5Series s(tmp / "p.h5", tmp / "p.xmf", l);
    const std::vector<double> x{0.0, 0.1, 0.2, 0.3};
    const std::vector<int> m{0, 1};
    {
        io::Hdf5Group g = s.addStep(0, 1e-3);
        g.dataset("x", {2, 2}, x.data(), "m");
        g.dataset("material", {2}, m.data(), "1");
    }
    io::XdmfFrame f;
    f.group = s.stepName(0);
    f.time = 1e-3;
    f.mesh = io::XdmfMesh::points(2, "x");
    f.attributes = {{"material", "material", {2}, "Scalar"}};
    s.addFrame(f);
    s.writeIndex();
    const auto t = readAttribute(tmp / "p.h5", "/step_000000", "time");
    EXPECT_EQ(t.first, std::vector<double>{1e-3});
    EXPECT_EQ(t.second, 1);
    EXPECT_EQ(readString(tmp / "p.h5", "/step_000000/material", "units"), "1");
    const std::string xmf = slurp(tmp / "p.xmf");
    EXPECT_NE(xmf.find("Polyvertex\" NumberOfElements=\"2\""),
              std::string::npos);
    EXPECT_NE(xmf.find("Dimensions=\"2 2\" NumberType=\"Float\" Precision=\"8\""
                       " Format=\"HDF\">p.h5:/step_000000/x"),
              std::string::npos);
    EXPECT_NE(xmf.find("AttributeType=\"Scalar\" Center=\"Node\""),
              std::string::npos);
}


TEST(Hdf5Series, errorsAreReported)
{
    // The exceptions are the report: no HDF5 error stacks on stderr
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const TempDir tmp;
    EXPECT_THROW(io::Hdf5Series(tmp / "none.h5", tmp / "none.xmf",
                                cellLayout(),
                                io::Hdf5Series::Mode::continueExisting),
                 std::runtime_error);
    io::Hdf5Series s(tmp / "run.h5", tmp / "run.xmf", cellLayout());
    EXPECT_THROW(s.rootValue("absent"), std::runtime_error);
    addCellStep(s, 0, 0.0);
    EXPECT_THROW(s.addStep(0, 0.0), std::runtime_error);  // exists
}
