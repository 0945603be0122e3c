// Particle output (Output.hpp): CSV snapshots, the HDF5 + XDMF series
#include "io/Output.hpp"

#include "atomicOutput.hpp"

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace dem
{

void writeCsvSnapshot(const std::string& file, const Simulation& sim)
{
    const ParticleSet& p = sim.particles;
    std::ostringstream os;
    os << "id,x,y,d,vx,vy,omega,fx,fy,torque\n" << std::setprecision(17);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        os << i << ',' << p.x[i].x() << ',' << p.x[i].y() << ','
           << 2.0*p.radius[i] << ',' << p.v[i].x() << ',' << p.v[i].y() << ','
           << p.omega[i] << ',' << p.f[i].x() << ',' << p.f[i].y() << ','
           << p.torque[i] << '\n';
    }
    try
    {
        io::AtomicOutput out(file);
        out.write(os.str());
        out.commit();
    }
    catch (const std::runtime_error& e)
    {
        throw InputError(e.what());
    }
}


bool haveHdf5() { return true; }


namespace
{

io::Hdf5Series createSeries(const std::string& stem)
{
    io::Hdf5Series::Layout layout;
    layout.collection = "particles";
    layout.digits = 6;
    layout.timeAsArray = true;
    try
    {
        return io::Hdf5Series(stem + ".h5", stem + ".xmf", layout);
    }
    catch (const std::runtime_error& e)
    {
        throw InputError(e.what());
    }
}


//- The run parameters, as attributes of "/"
void runAttributes(io::Hdf5Group root, const Simulation& sim)
{
    root.attribute("depth", std::vector<double>{sim.particles.depth});
    root.attribute("domainMin",
        std::vector<double>{sim.domain.lo.x(), sim.domain.lo.y()});
    root.attribute("domainMax",
        std::vector<double>{sim.domain.hi.x(), sim.domain.hi.y()});
    root.attribute("periodic", std::vector<double>{
        double(sim.domain.periodicX), double(sim.domain.periodicY)});
    root.attribute("timeStep", std::vector<double>{sim.dt});
    root.attribute("software", std::string("cfdDem2D dem library"));
}


//- The index entry of a step with n particles: disks as points
io::XdmfFrame frame(const std::string& group, double time, std::size_t n)
{
    io::XdmfFrame f;
    f.group = group;
    f.time = time;
    f.mesh = io::XdmfMesh::points(n, "x");
    f.attributes = {{"v", "v", {n, 3}, "Vector"}, {"f", "f", {n, 3}, "Vector"},
                    {"d", "d", {n}, "Scalar"},
                    {"omega", "omega", {n}, "Scalar"}};
    return f;
}

} // namespace


Hdf5Writer::Hdf5Writer(const std::string& stem)
:
    series_(createSeries(stem))
{}


Hdf5Writer::~Hdf5Writer() = default;


void Hdf5Writer::write(const Simulation& sim)
{
    const ParticleSet& p = sim.particles;
    const std::size_t n = p.size();
    if (nSteps() == 0)
    {
        runAttributes(series_.root(), sim);
    }
    std::vector<double> x(2*n), v(3*n, 0.0), f(3*n, 0.0), d(n), w(n);
    std::vector<int> mat(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        x[2*i] = p.x[i].x();
        x[2*i + 1] = p.x[i].y();
        v[3*i] = p.v[i].x();
        v[3*i + 1] = p.v[i].y();
        f[3*i] = p.f[i].x();
        f[3*i + 1] = p.f[i].y();
        d[i] = 2.0*p.radius[i];
        w[i] = p.omega[i];
        mat[i] = p.material[i];
    }
    const long id = nSteps();
    // callers catch dem::InputError, as for creating the series
    try
    {
        {
            io::Hdf5Group g = series_.addStep(id, sim.time());
            g.dataset("x", {n, 2}, x.data(), "m");
            g.dataset("v", {n, 3}, v.data(), "m/s");
            g.dataset("f", {n, 3}, f.data(), "N");
            g.dataset("d", {n}, d.data(), "m");
            g.dataset("omega", {n}, w.data(), "rad/s");
            g.dataset("material", {n}, mat.data(), "1");
        }   // the step's group is closed before the index names it
        series_.addFrame(frame(series_.stepName(id), sim.time(), n));
        series_.writeIndex();
    }
    catch (const std::runtime_error& e)
    {
        throw InputError(e.what());
    }
}


int runCase(CaseInput& c)
{
    Simulation& sim = c.sim;
    const OutputSettings& o = c.output;
    std::filesystem::create_directories(o.directory);
    std::unique_ptr<Hdf5Writer> h5;
    if (o.hdf5) h5 = std::make_unique<Hdf5Writer>(o.directory + "/particles");
    int k = 0;
    auto output = [&]
    {
        if (o.csv)
        {
            char name[32];
            std::snprintf(name, sizeof(name), "/particles_%06d.csv", k);
            writeCsvSnapshot(o.directory + name, sim);
        }
        if (h5) h5->write(sim);
        ++k;
    };
    sim.setup();
    output();
    double next = o.interval > 0.0 ? o.interval : c.endTime;
    const double eps = 1e-9*sim.dt;
    while (sim.time() < c.endTime - eps)
    {
        const double target = std::min(next, c.endTime);
        sim.advance(target - sim.time());
        if (sim.time() >= next - eps || sim.time() >= c.endTime - eps)
        {
            output();
            next += o.interval > 0.0 ? o.interval : c.endTime;
        }
    }
    return k;
}

} // namespace dem
