#include "packing/Packing.hpp"
#include "packing/PackingProgress.hpp"

#include "Simulation.hpp"

#include "csvReader.hpp"
#include "machineMemory.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

namespace dem
{

namespace
{

//- Deterministic uniform [0, 1): 53 high bits of mt19937_64
struct Uniform
{
    std::mt19937_64 g;
    explicit Uniform(std::uint64_t seed) : g(seed) {}
    double operator()() { return (g() >> 11)*0x1.0p-53; }
    double operator()(double a, double b) { return a + (b - a)*(*this)(); }
};

constexpr double hexLimit = 0.90689968211710892;   // pi/(2 sqrt 3)

void say(const PackingRequest& r, const std::string& s)
{
    if (r.log) r.log(s);
}

//- A number in a message, 3 significant digits
std::string num(double v)
{
    std::ostringstream os;
    os << std::setprecision(3) << v;
    return os.str();
}

double solidFraction(const std::vector<double>& d, double area)
{
    double a = 0.0;
    for (double di : d) a += 0.25*pi*di*di;
    return a/area;
}

std::vector<double> diameters(const PackingRequest& r, Uniform& u)
{
    std::vector<double> d(r.count, r.diameter);
    if (r.diameterSpread > 0.0)
    {
        double sumD2 = 0.0;
        for (double& di : d)
        {
            di = r.diameter*(1.0 + r.diameterSpread*(2.0*u() - 1.0));
            sumD2 += di*di;
        }
        // Rescale so that the mean of d^2 is its expected value
        // d^2 (1 + spread^2/3): the solid area is then exactly the one the
        // nominal diameter was chosen for (a porosity target is met exactly,
        // not only to the sampling error of the spread)
        const double expected = r.diameter*r.diameter
           *(1.0 + r.diameterSpread*r.diameterSpread/3.0)*d.size();
        const double k = std::sqrt(expected/sumD2);
        for (double& di : d)
        {
            di *= k;
        }
    }
    return d;
}

void addBoxWalls(Simulation& sim, const Domain& box, bool top)
{
    if (!box.periodicX)
    {
        sim.walls.push_back(Wall::halfPlane(box.lo, Vec2(1.0, 0.0)));
        sim.walls.push_back(Wall::halfPlane(box.hi, Vec2(-1.0, 0.0)));
    }
    if (!box.periodicY)
    {
        sim.walls.push_back(Wall::halfPlane(box.lo, Vec2(0.0, 1.0)));
        if (top)
        {
            sim.walls.push_back(Wall::halfPlane(box.hi, Vec2(0.0, -1.0)));
        }
    }
}

Packing finish
(
    const Simulation& sim, const PackingRequest& r, const Domain& box,
    const char* method
)
{
    Packing p;
    p.box = box;
    p.x = sim.particles.x;
    p.d.resize(sim.particles.size());
    for (std::size_t i = 0; i < p.d.size(); ++i)
    {
        p.d[i] = 2.0*sim.particles.radius[i];
        box.wrap(p.x[i]);
    }
    p.hydroFactor = r.hydroFactor;
    p.porosity = porosity(p.d, box.area(), 1.0);
    p.hydroPorosity = porosity(p.d, box.area(), r.hydroFactor);
    p.maxOverlap = maxRelativeOverlap(p.x, p.d, box);
    p.steps = sim.steps();
    p.seed = r.seed;
    p.method = method;
    return p;
}


// * * * * * * * * * * * * * * * Compaction  * * * * * * * * * * * * * * * //

//- No net momentum (a drifting gas piles up against a wall), fixed r.m.s.
//  speed vRms
void thermostat(Simulation& sim, int count, double vRms)
{
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : sim.particles.v) mean += v;
    mean /= double(count);
    for (Vec2& v : sim.particles.v) v -= mean;
    double v2 = 0.0;
    for (const Vec2& v : sim.particles.v) v2 += v.squaredNorm();
    if (v2 <= 0.0) return;
    const double scale = vRms*std::sqrt(count/v2);
    for (Vec2& v : sim.particles.v) v *= scale;
}

//- The disks of diameters d at uniform random positions in the box,
//  radii scaled by s0, and the box walls
void placeGas
(
    Simulation& sim, const PackingRequest& r, const std::vector<double>& d,
    double s0, double rho, Uniform& u
)
{
    const Domain& box = r.box;
    sim.domain = box;
    sim.warn = [](const std::string&) {};
    for (int i = 0; i < r.count; ++i)
    {
        const double ri = 0.5*d[i];
        const double mx = box.periodicX ? 0.0 : ri;
        const double my = box.periodicY ? 0.0 : ri;
        const Vec2 x(u(box.lo.x() + mx, box.hi.x() - mx),
                     u(box.lo.y() + my, box.hi.y() - my));
        sim.particles.add(x, d[i], rho);
    }
    for (int i = 0; i < r.count; ++i)
    {
        sim.particles.setRadius(i, s0*0.5*d[i]);
    }
    addBoxWalls(sim, box, true);
}

//- Radii grown linearly from s0 d/2 to d/2 over nGrow steps of the hot gas
void grow
(
    Simulation& sim, const PackingRequest& r, const std::vector<double>& d,
    double s0, double vRms, long nGrow
)
{
    PackingProgress progress(r, "compaction growth");
    // radii grow every 10 steps (increments of ~1e-4 d)
    for (long s = 1; s <= nGrow; ++s)
    {
        const double scale = s0 + (1.0 - s0)*double(s)/double(nGrow);
        if (s % 10 == 0 || s == nGrow)
        {
            for (int i = 0; i < r.count; ++i)
            {
                sim.particles.setRadius(i, scale*0.5*d[i]);
            }
        }
        sim.step();
        if (s % 50 == 0)
        {
            thermostat(sim, r.count, vRms);
            progress.report(s, nGrow, true,
                "radii at " + num(scale) + " of their final size");
        }
    }
}

//- Damped steps, 200 at a time, until the overlaps are within tolerance
//  (or maxRelaxSteps); returns the number of steps
long relax(Simulation& sim, const PackingRequest& r)
{
    PackingProgress progress(r, "compaction relaxation");
    double ov = sim.maxRelativeOverlap();
    long steps = 0;
    while (ov > 2.0*r.overlapTolerance && steps < r.maxRelaxSteps)
    {
        for (int k = 0; k < 200; ++k) sim.step();
        steps += 200;
        ov = sim.maxRelativeOverlap();
        progress.report(steps, r.maxRelaxSteps, false, "largest overlap "
            + num(ov) + " d (target " + num(2.0*r.overlapTolerance) + " d)");
    }
    return steps;
}

//- The hot gas: elastic (e = 1; an inelastic gas clusters), frictionless,
//  purely repulsive contacts (a pulling dashpot makes disks stick), zero
//  net momentum and a fixed r.m.s. speed by rescaling (thermostat), so
//  that collisions keep the density uniform while the disks grow.  Time
//  unit t_c; returns the r.m.s. speed
double startHotGas
(
    Simulation& sim, const PackingRequest& r, double dMin, double rho,
    double tc, Uniform& u
)
{
    const double mMin = rho*pi*0.25*dMin*dMin;
    ContactLaw law = ContactLaw::linearFromCollisionTime(tc, 1.0, 0.5*mMin);
    law.noAttraction = true;
    sim.materials.set(0, law);
    sim.dt = tc/20.0;
    sim.viscousDamping = 0.0;
    // a wide skin: the hot gas moves 0.01 d per step
    sim.skin = 0.4*dMin;
    // r.m.s. speed from growthSpeed (default 0.2 d / t_c: collisions
    // overlap by a few per cent of d during growth, removed by the final
    // relaxation)
    const double vRms = r.growthSpeed*dMin/tc;
    for (int i = 0; i < r.count; ++i)
    {
        const double phiA = 2.0*pi*u();
        sim.particles.v[i] = vRms*Vec2(std::cos(phiA), std::sin(phiA));
    }
    sim.setup();
    thermostat(sim, r.count, vRms);
    sim.setup();
    return vRms;
}

Packing compaction(const PackingRequest& r)
{
    Uniform u(r.seed);
    const Domain& box = r.box;
    const std::vector<double> d = diameters(r, u);
    const double phi = solidFraction(d, box.area());
    const double s0 = std::sqrt(std::min(1.0, 0.2/phi));

    Simulation sim;
    const double rho = 1000.0;
    placeGas(sim, r, d, s0, rho, u);

    // Lubachevsky-Stillinger-like growth in a hot gas, then damped to rest
    const double dMin = *std::min_element(d.begin(), d.end());
    const double tc = 1e-3;
    const double vRms = startHotGas(sim, r, dMin, rho, tc, u);

    // growth: linear in time over nGrow steps
    // default: five crossings of the box at the gas speed (long density
    // waves must relax), at least 4000 steps; O(sqrt N) steps, O(N^1.5)
    // work
    const double crossing =
        std::max(box.length().x(), box.length().y())/(vRms*sim.dt);
    const long nGrow = r.growthSteps > 0
        ? r.growthSteps
        : std::max(4000L, static_cast<long>(5.0*crossing));
    say(r, "compaction: growing " + std::to_string(r.count)
        + " disks to solid fraction " + std::to_string(phi));
    grow(sim, r, d, s0, vRms, nGrow);
    // at rest: stop the gas, damp, push the remaining overlaps out
    for (Vec2& v : sim.particles.v) v.setZero();
    sim.viscousDamping = 0.5/tc;
    const long relaxSteps = relax(sim, r);
    Packing p = finish(sim, r, box, "compaction");
    if (p.maxOverlap > r.overlapTolerance)
    {
        std::ostringstream os;
        os << "target unreachable: the packing jammed at real solid fraction "
           << phi << " (porosity " << p.porosity << ", hydrodynamic porosity "
           << p.hydroPorosity << " with d_h = " << r.hydroFactor
           << " d): largest overlap " << p.maxOverlap
           << " d after " << relaxSteps << " relaxation steps exceeds the "
           << "tolerance " << r.overlapTolerance
           << " d; random disk packings jam near solid fraction 0.82-0.84:"
           << " ask for fewer or smaller disks (a higher porosity)";
        throw UnreachableTarget(os.str());
    }
    say(r, "compaction: done after " + std::to_string(sim.steps())
        + " steps, largest overlap " + std::to_string(p.maxOverlap) + " d");
    return p;
}


// * * * * * * * * * * * * * * * Deposition  * * * * * * * * * * * * * * * //

//- Index of the fastest disk
std::size_t fastest(const Simulation& sim)
{
    const std::vector<Vec2>& v = sim.particles.v;
    std::size_t k = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
    {
        if (v[i].squaredNorm() > v[k].squaredNorm()) k = i;
    }
    return k;
}

//- Steps, 500 at a time, until every disk is slower than vRest after the
//  fall time; from the fall time on, a background damping of rate
//  4/fallTime (the terminal speed under gravity is then a quarter of the
//  fall speed: disks still slide into stable places) stops what contacts
//  alone cannot, a disk rolling on the floor without rolling resistance.
//  UnreachableTarget if not at rest within maxSettleFallTimes fall times
void settle
(
    Simulation& sim, const PackingRequest& r, double fallTime, double vRest
)
{
    PackingProgress progress(r, "deposition settling");
    const double tMax = r.maxSettleFallTimes*fallTime;
    const long maxSteps = static_cast<long>(std::ceil(tMax/sim.dt));
    while (true)
    {
        for (int k = 0; k < 500; ++k) sim.step();
        const std::size_t i = fastest(sim);
        const double vmax = sim.particles.v[i].norm();
        if (sim.time() >= fallTime)
        {
            sim.viscousDamping = 4.0/fallTime;
            if (vmax < vRest) return;
        }
        if (sim.time() > tMax)
        {
            std::ostringstream os;
            os << "target unreachable: the deposition did not come to rest"
               << " within " << r.maxSettleFallTimes << " fall times ("
               << sim.time() << " s simulated, " << sim.steps()
               << " steps): disk " << i << " (d = "
               << 2.0*sim.particles.radius[i] << " m) still moves at "
               << vmax << " m/s, at rest is below " << vRest
               << " m/s (1e-5 sqrt(g d_min)); more rolling friction or"
               << " friction, or a smaller diameter spread (the smallest"
               << " disk sets the time step and the rest speed), settles"
               << " sooner";
            throw UnreachableTarget(os.str());
        }
        progress.report(sim.steps(), maxSteps, false, "t = " + num(sim.time())
            + " s, fastest disk " + num(vmax) + " m/s (at rest below "
            + num(vRest) + " m/s)");
    }
}

//- The bed region: the box from its bottom to the top of the highest disk
Domain bedRegion(const Simulation& sim, const Domain& box)
{
    double top = box.lo.y();
    for (std::size_t i = 0; i < sim.particles.size(); ++i)
    {
        top = std::max(top, sim.particles.x[i].y() + sim.particles.radius[i]);
    }
    Domain bed = box;
    bed.periodicY = false;
    bed.hi.y() = top;
    return bed;
}

//- The deposit at rest as a packing of its bed; UnreachableTarget if its
//  largest overlap exceeds the tolerance
Packing finishDeposit
(
    const Simulation& sim, const PackingRequest& r, const Domain& box
)
{
    Packing p = finish(sim, r, bedRegion(sim, box), "deposition");
    if (p.maxOverlap > r.overlapTolerance)
    {
        std::ostringstream os;
        os << "target unreachable: the deposit came to rest with a largest"
           << " overlap of " << p.maxOverlap << " d, above the tolerance "
           << r.overlapTolerance << " d";
        throw UnreachableTarget(os.str());
    }
    say(r, "deposition: at rest after " + std::to_string(sim.steps())
        + " steps, largest overlap " + num(p.maxOverlap) + " d");
    return p;
}

Packing deposition(const PackingRequest& r)
{
    Uniform u(r.seed);
    const Domain& box = r.box;
    const std::vector<double> d = diameters(r, u);
    const double dMax = *std::max_element(d.begin(), d.end());
    const double dMin = *std::min_element(d.begin(), d.end());
    const double W = box.length().x();
    const double a = 1.25*dMax;
    const int perRow = std::max(1, static_cast<int>(std::floor(W/a)));
    const int rows = (r.count + perRow - 1)/perRow;

    Simulation sim;
    sim.domain = box;
    sim.domain.periodicY = false;
    sim.domain.hi.y() = std::max(box.hi.y(), box.lo.y() + (rows + 2)*a);
    sim.warn = [](const std::string&) {};
    const double rho = 2500.0;
    for (int i = 0; i < r.count; ++i)
    {
        const int row = i/perRow, col = i % perRow;
        const Vec2 x
        (
            box.lo.x() + (col + 0.5)*W/perRow + u(-0.1, 0.1)*(a - dMax),
            box.lo.y() + (row + 0.5)*a + 0.5*dMax
        );
        sim.particles.add(x, d[i], rho, 0, Vec2(u(-0.01, 0.01), 0.0));
    }
    Domain wallsBox = sim.domain;
    addBoxWalls(sim, wallsBox, false);
    sim.gravity = Vec2(0.0, -r.gravity);

    // stiffness: static overlap under the bed weight below tol/10 of d
    const double bedHeight = rows*a;
    const double kn = std::max
    (
        1.0, 10.0*rho*r.gravity*bedHeight*sim.particles.depth/r.overlapTolerance
    );
    const double mMin = rho*pi*0.25*dMin*dMin*sim.particles.depth;
    ContactLaw law = ContactLaw::linearFromStiffness(kn, 0.3, r.friction);
    law.noAttraction = true;
    law.rollingFriction = r.rollingFriction;
    sim.materials.set(0, law);
    const double tc = law.collisionTime(0.5*mMin, 0.25*dMin, 1.0, 1.0);
    sim.dt = tc/25.0;
    sim.setup();

    const double fallTime = std::sqrt(2.0*(rows + 2)*a/r.gravity);
    const double vRest = 1e-5*std::sqrt(r.gravity*dMin);
    say(r, "deposition: " + std::to_string(r.count) + " disks, t_c = "
        + std::to_string(tc) + " s");
    settle(sim, r, fallTime, vRest);
    return finishDeposit(sim, r, box);
}

} // namespace


// * * * * * * * * * * * * * * * Public  * * * * * * * * * * * * * * * * * //

double porosity(const std::vector<double>& d, double area, double f)
{
    double a = 0.0;
    for (double di : d) a += 0.25*pi*f*f*di*di;
    return 1.0 - a/area;
}


namespace
{

//- InputError unless the box and the ranges of the request are valid
void checkRanges(const PackingRequest& r)
{
    r.box.validate();
    if (!(r.hydroFactor > 0.0 && r.hydroFactor <= 1.0))
    {
        throw InputError("hydroFactor must be in (0, 1], got "
            + std::to_string(r.hydroFactor));
    }
    if (!(r.diameterSpread >= 0.0 && r.diameterSpread < 1.0))
    {
        throw InputError("diameterSpread must be in [0, 1)");
    }
    if (!(r.overlapTolerance > 0.0))
    {
        throw InputError("overlapTolerance must be > 0");
    }
    if (r.count < 0) throw InputError("count must be >= 0");
    if (!(r.rollingFriction >= 0.0))
    {
        throw InputError("rollingFriction must be >= 0, got "
            + std::to_string(r.rollingFriction));
    }
    if (!(r.maxSettleFallTimes > 0.0) || r.maxRelaxSteps < 0)
    {
        throw InputError("maxSettleFallTimes must be > 0 and maxRelaxSteps"
            " >= 0");
    }
}

//- InputError unless each side of the box is at least 2.2 d_max
void checkBoxSides(const PackingRequest& r)
{
    const double dMax = r.diameter*(1.0 + r.diameterSpread);
    for (int dim = 0; dim < 2; ++dim)
    {
        if (r.box.length()[dim] < 2.2*dMax)
        {
            std::ostringstream os;
            os << "box " << r.box.length().x() << " x "
               << r.box.length().y() << " m too small for disks of"
               << " diameter up to " << dMax << " m: each side must be at"
               << " least 2.2 times that";
            throw InputError(os.str());
        }
    }
}

} // namespace


PackingRequest resolveRequest(const PackingRequest& req)
{
    PackingRequest r = req;
    checkRanges(r);
    const double A = r.box.area();
    const double f2 = r.hydroFactor*r.hydroFactor;
    // mean of d^2 for a uniform spread s: d^2 (1 + s^2/3)
    const double d2Factor = 1.0 + r.diameterSpread*r.diameterSpread/3.0;
    const bool havePorosity = r.targetPorosity >= 0.0;
    if (havePorosity && !(r.targetPorosity < 1.0))
    {
        throw InputError("porosity must be in [0, 1), got "
            + std::to_string(r.targetPorosity));
    }
    const int given = (r.count > 0) + (r.diameter > 0.0) + havePorosity;
    if (given != 2)
    {
        throw InputError("give exactly two of count, diameter and porosity "
            "(got " + std::to_string(given) + ")");
    }
    if (havePorosity && r.count > 0)
    {
        r.diameter = std::sqrt
        (
            (1.0 - r.targetPorosity)*A/(r.count*0.25*pi*f2*d2Factor)
        );
    }
    else if (havePorosity)
    {
        const double n =
            (1.0 - r.targetPorosity)*A/(0.25*pi*f2*r.diameter*r.diameter
           *d2Factor);
        if (!(n < std::numeric_limits<int>::max()))
        {
            std::ostringstream os;
            os << "porosity " << r.targetPorosity << " with diameter "
               << r.diameter << " m needs " << n << " disks in this box,"
               << " more than the " << std::numeric_limits<int>::max()
               << " a packing can hold";
            throw InputError(os.str());
        }
        r.count = static_cast<int>(std::lround(n));
        if (r.count < 1)
        {
            throw UnreachableTarget("porosity " + std::to_string(
                r.targetPorosity) + " needs less than one disk in this box");
        }
    }
    const double phiReal =
        r.count*0.25*pi*r.diameter*r.diameter*d2Factor/A;
    if (phiReal > hexLimit)
    {
        std::ostringstream os;
        os << "target unreachable: " << r.count << " disks of d = "
           << r.diameter << " m cover a real solid fraction " << phiReal
           << " of the box (hydrodynamic porosity "
           << 1.0 - phiReal*f2 << " with d_h = " << r.hydroFactor
           << " d), above the densest disk packing pi/(2 sqrt 3) = "
           << hexLimit;
        throw UnreachableTarget(os.str());
    }
    checkBoxSides(r);
    return r;
}


double packingBytesPerDisk(const PackingRequest& r)
{
    // neighbour pairs a disk: half the disks within d_max + skin (skin at
    // most 0.4 d_min) at the solid fraction of the compacted box, or of
    // the densest packing for a deposit
    const double s = r.diameterSpread;
    const double reach = 1.0 + s + 0.4*(1.0 - s);
    const bool deposit = r.method == PackingRequest::Method::deposition;
    const double phi = deposit
        ? hexLimit
        : std::min(hexLimit, r.count*0.25*pi*r.diameter*r.diameter
              *(1.0 + s*s/3.0)/r.box.area());
    const double pairs = 2.0*phi*reach*reach;
    // walls: the non-periodic sides; a deposit has a floor and no lid
    const double walls = 2.0*(!r.box.periodicX)
        + (deposit ? 1.0 : 2.0*(!r.box.periodicY));
    // a pair: the list entry twice (a rebuild keeps the old list for the
    // history), the linked-cell candidate, the force record (force and two
    // torques), its energy and its crossing-block index
    const double pair = 2.0*sizeof(PairEntry) + sizeof(std::pair<int, int>)
        + 4.0*sizeof(double) + sizeof(double) + sizeof(int);
    // a disk: its state (4 vectors, 10 scalars, material, fixed flag)
    // twice (vectors grown by doubling), once more for the final overlap
    // check; the list's build positions and radii; the cell grid (at most
    // 4 cells a disk, 2 index arrays of them, 2 of disks); each wall's
    // contact history, force, energy and overlap; the packing's diameters
    // and result
    const double state = 4.0*sizeof(Vec2) + 10.0*sizeof(double)
        + sizeof(int) + sizeof(std::uint8_t);
    const double disk = 3.0*state + sizeof(Vec2) + sizeof(double)
        + 10.0*sizeof(int)
        + walls*(sizeof(ContactHistory) + sizeof(Vec2) + 2.0*sizeof(double))
        + sizeof(Vec2) + 2.0*sizeof(double);
    return disk + pairs*pair;
}


double packingBytes(const PackingRequest& r)
{
    return double(r.count)*packingBytesPerDisk(r);
}


std::string memoryShortfall(const PackingRequest& r)
{
    const double need = packingBytes(r);
    const double have = io::physicalMemoryBytes();
    if (!(have > 0.0) || need <= have) return std::string();
    const double GiB = 1024.0*1024.0*1024.0;
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << "needs about " << need/GiB
       << " GiB (" << r.count << " disks of about "
       << std::lround(packingBytesPerDisk(r)) << " bytes: particle state,"
       << " neighbour pairs with their contact history, contact forces, the"
       << " packing's arrays), more than this"
       << " machine's " << have/GiB << " GiB of memory";
    return os.str();
}


Packing makePacking(const PackingRequest& req)
{
    const PackingRequest r = resolveRequest(req);
    const std::string shortfall = memoryShortfall(r);
    if (!shortfall.empty())
    {
        throw InputError("count " + std::to_string(r.count) + " "
            + shortfall);
    }
    return r.method == PackingRequest::Method::compaction
         ? compaction(r) : deposition(r);
}


double maxRelativeOverlap
(
    const std::vector<Vec2>& x, const std::vector<double>& d,
    const Domain& box
)
{
    ParticleSet p;
    for (std::size_t i = 0; i < x.size(); ++i) p.add(x[i], d[i], 1.0);
    double m = 0.0;
    for (const auto& [i, j] : linkedCellPairs(p, box, 0.0))
    {
        const double dist = box.minimumImage(x[j] - x[i]).norm();
        const double ov = 0.5*(d[i] + d[j]) - dist;
        m = std::max(m, ov/std::min(d[i], d[j]));
    }
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const double r = 0.5*d[i];
        if (!box.periodicX)
        {
            m = std::max(m, (box.lo.x() + r - x[i].x())/d[i]);
            m = std::max(m, (x[i].x() + r - box.hi.x())/d[i]);
        }
        if (!box.periodicY)
        {
            m = std::max(m, (box.lo.y() + r - x[i].y())/d[i]);
            m = std::max(m, (x[i].y() + r - box.hi.y())/d[i]);
        }
    }
    return m;
}


void writeCsv(const std::string& file, const Packing& p)
{
    std::ofstream os(file);
    if (!os) throw InputError("cannot write '" + file + "'");
    os << "x,y,d\n" << std::setprecision(17);
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        os << p.x[i].x() << ',' << p.x[i].y() << ',' << p.d[i] << '\n';
    }
    if (!os) throw InputError("error writing '" + file + "'");
}


void readCsv
(
    const std::string& file, std::vector<Vec2>& x, std::vector<double>& d
)
{
    x.clear();
    d.clear();
    io::CsvTable t;
    try
    {
        t = io::readCsvFile(file);
    }
    catch (const io::CsvError& e)
    {
        throw InputError(e.what());
    }
    const auto ix = t.column("x");
    const auto iy = t.column("y");
    const auto id = t.column("d");
    if (!ix || !iy || !id)
    {
        throw InputError(file + " line " + std::to_string(t.headerLine)
            + ": header must name columns x, y, d");
    }
    for (std::size_t k = 0; k < t.rows.size(); ++k)
    {
        try
        {
            x.emplace_back(io::cellNumber(t, k, *ix), io::cellNumber(t, k, *iy));
            d.push_back(io::cellNumber(t, k, *id));
        }
        catch (const io::CsvError& e)
        {
            throw InputError(file + " line " + std::to_string(e.line()) + ": "
                + e.what());
        }
    }
}

} // namespace dem
