// Physical-unit driver of a case (CaseRunner.hpp)
#include "CaseRunner.hpp"

#include "Simulation.hpp"
#include "io/Hdf5Writer.hpp"
#include "io/SteadyState.hpp"
#include "io/UnitConverter.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

namespace lbm
{

namespace
{

std::string outputDir(const CaseConfig& c)
{
    std::filesystem::path p(c.outputDirectory);
    if (p.is_relative())
    {
        p = std::filesystem::path(c.caseDirectory) / p;
    }
    return p.lexically_normal().string();
}

std::string humanSeconds(double s)
{
    std::ostringstream os;
    os << std::fixed << std::setprecision(s < 100 ? 1 : 0) << s << " s";
    return os.str();
}

//- Keep the header and the rows of steps <= last of a time-series CSV
//  (first column: step); a missing file is left missing
void keepTimeSeriesUpTo(const std::string& path, long last)
{
    std::ifstream in(path);
    if (!in)
    {
        return;
    }
    std::string kept, line;
    bool header = true;
    while (std::getline(in, line))
    {
        if (header || std::strtol(line.c_str(), nullptr, 10) <= last)
        {
            kept += line + "\n";
        }
        header = false;
    }
    in.close();
    std::ofstream(path, std::ios::trunc) << kept;
}


} // namespace


long firstNonFiniteCell(const Simulation& sim)
{
    for (std::size_t n = 0; n < sim.grid().size(); ++n)
    {
        if
        (
            !std::isfinite(sim.rho()[n]) || !std::isfinite(sim.ux()[n])
         || !std::isfinite(sim.uy()[n])
        )
        {
            return static_cast<long>(n);
        }
    }
    return -1;
}


double maxSpeed(const Simulation& sim)
{
    double m = 0.0;
    for (std::size_t n = 0; n < sim.grid().size(); ++n)
    {
        m = std::max(m, std::hypot(sim.ux()[n], sim.uy()[n]));
    }
    return m;
}


PhysicalInput physicalInput(const CaseConfig& c)
{
    PhysicalInput pin;
    pin.h = c.spacing;
    pin.rho = c.density;
    pin.nu = c.kinematicViscosity;
    pin.pressureDrop = c.pressureDrop;
    pin.velocityEstimate = c.velocityEstimate;
    pin.tauMax = c.tauMax;
    pin.maxDensityVariation = c.maxDensityVariation;
    pin.maxMach = c.maxMach;
    pin.tau = c.tau;
    return pin;
}


RunResult runCase(const CaseConfig& c, std::ostream& log)
{
    const auto wall0 = std::chrono::steady_clock::now();
    for (const std::string& w : c.warnings)
    {
        log << "Warning: " << w << "\n";
    }

    const PhysicalInput pin = physicalInput(c);
    const UnitConverter units(pin);
    log << units.report() << std::flush;

    LatticeSetup s;
    s.grid = Grid{c.nx(), c.ny()};
    s.bc.x = boundaryXFromName(c.boundaryX);
    s.bc.y = boundaryYFromName(c.boundaryY);
    s.tau = units.tau();
    s.collision = c.collision;
    s.Lambda = c.magicParameter;
    s.kernel = kernelFromName(c.kernel);
    const double drho = units.pressureToLatticeDensity(c.pressureDrop);
    const bool periodicX = s.bc.x == BoundaryX::periodic;
    if (periodicX)
    {
        s.gx = units.forceDensityToLattice(c.pressureDrop / c.lengthX);
        s.forceWeighting = forceWeightingFromName(c.bodyForceOn);
    }
    else
    {
        s.bc.rhoIn = 1.0 + 0.5 * drho;
        s.bc.rhoOut = 1.0 - 0.5 * drho;
    }

    std::vector<Disk> disks;
    double solidArea = 0.0;
    double dMean = 0.0;
    for (const ParticleInput& p : c.particles)
    {
        Disk d;
        d.x = p.x / c.spacing;
        d.y = p.y / c.spacing;
        d.r = 0.5 * c.hydrodynamicFactor * p.d / c.spacing;
        d.vx = units.velocityToLattice(p.u);
        d.vy = units.velocityToLattice(p.v);
        d.omega = p.omega * units.dt();
        disks.push_back(d);
        const double dh = c.hydrodynamicFactor * p.d;
        solidArea += M_PI * dh * dh / 4.0;
        dMean += p.d;
    }
    const std::size_t N = c.particles.size();
    if (N > 0) { dMean /= N; }
    const double area = c.lengthX * c.lengthY;
    const double porosity = 1.0 - solidArea / area;

    Simulation sim(s, disks);
    // The steady-state monitor's memory, stored in the checkpoint (JSON)
    std::string runnerState;
    const bool restarted = !c.restartFrom.empty();
    if (restarted)
    {
        sim.readCheckpoint(c.restartFrom, &runnerState);
        log << "Restarted from " << c.restartFrom << " at step "
            << sim.stepCount() << "\n";
    }
    double epsSum = 0.0;
    for (const SolidCell& sc : sim.solids().cells) { epsSum += sc.eps; }
    const double porosityLattice = 1.0 - epsSum / s.grid.size();

    log << "Lattice " << s.grid.nx << " x " << s.grid.ny << ", "
        << c.collision << (c.collision == "TRT"
            ? " (Lambda = " + std::to_string(c.magicParameter) + ")" : "")
        << ", kernel " << c.kernel
        << ", " << N << " particles, porosity " << porosity
        << " (lattice " << porosityLattice << ")\n";
    if (periodicX)
    {
        log << "x periodic: pressure drop imposed as body force " << s.gx
            << " (lattice units) on the " << c.bodyForceOn << "\n";
    }
    else
    {
        log << "Pressure inlet/outlet: rho_in - rho_out = " << drho
            << " (lattice units)\n";
    }

    const std::string dir = outputDir(c);
    std::filesystem::create_directories(dir);
    {
        // The packing actually used (random ones are reproducible from it)
        std::ofstream pc(dir + "/particles.csv");
        pc << "x,y,d,u,v,omega\n" << std::setprecision(12);
        for (const ParticleInput& p : c.particles)
        {
            pc << p.x << "," << p.y << "," << p.d << "," << p.u << "," << p.v
               << "," << p.omega << "\n";
        }
    }
    const long restartStep = sim.stepCount();
    if (restarted)
    {
        // Rows the interrupted run wrote after its checkpoint go: the
        // series then continues as the uninterrupted run's
        keepTimeSeriesUpTo(dir + "/timeSeries.csv", restartStep);
    }
    // A restart into a folder without the series starts a new one
    const std::string tsPath = dir + "/timeSeries.csv";
    const bool continueSeries = restarted && std::filesystem::exists(tsPath)
        && std::filesystem::file_size(tsPath) > 0;
    std::ofstream ts(tsPath, continueSeries ? std::ios::app : std::ios::trunc);
    if (!continueSeries)
    {
        ts << "step,time_s,Fx_N_per_m,Fy_N_per_m,inletVelocity_m_s,"
              "outletVelocity_m_s,change\n";
    }
    ts << std::setprecision(10);

    std::unique_ptr<Hdf5Writer> h5;
    if (c.hdf5)
    {
        const std::map<std::string, double> attributes{
                {"spacing_m", c.spacing}, {"dt_s", units.dt()},
                {"tau", units.tau()}, {"density_kg_m3", c.density},
                {"kinematicViscosity_m2_s", c.kinematicViscosity},
                {"pressureDrop_Pa", c.pressureDrop},
                {"hydrodynamicFactor", c.hydrodynamicFactor},
                {"nParticles", double(N)}};
        if (restarted)
        {
            // Continue the series: keep the frames the uninterrupted run
            // also writes (the periodic ones up to the checkpoint), drop
            // later ones and the interrupted run's end-of-run frame
            const long every = c.fieldsInterval;
            h5 = std::make_unique<Hdf5Writer>
            (
                dir + "/fields", s.grid.nx, s.grid.ny, c.spacing, attributes,
                [every, restartStep](long step)
                {
                    return every > 0 && step % every == 0
                        && step <= restartStep;
                }
            );
        }
        else
        {
            h5 = std::make_unique<Hdf5Writer>
            (
                dir + "/fields", s.grid.nx, s.grid.ny, c.spacing, attributes
            );
        }
    }
    std::vector<double> epsField(s.grid.size()), BField(s.grid.size());
    for (std::size_t n = 0; n < s.grid.size(); ++n)
    {
        epsField[n] = sim.solids().eps(n);
        BField[n] = sim.B(n);
    }
    // Physical copies of the last good macroscopic state
    std::vector<double> rhoP(s.grid.size(), c.density), pP(s.grid.size(), 0.0);
    std::vector<double> uxP(s.grid.size(), 0.0), uyP(s.grid.size(), 0.0);
    long lastGoodStep = 0;
    const double pScale = c.density * D2Q9::cs2 * c.spacing * c.spacing
        / (units.dt() * units.dt());
    auto keepGood = [&]()
    {
        for (std::size_t n = 0; n < s.grid.size(); ++n)
        {
            rhoP[n] = c.density * sim.rho()[n];
            pP[n] = (sim.rho()[n] - 1.0) * pScale;
            uxP[n] = units.velocityToPhysical(sim.ux()[n]);
            uyP[n] = units.velocityToPhysical(sim.uy()[n]);
        }
        lastGoodStep = sim.stepCount();
    };
    auto writeFields = [&]()
    {
        if (!h5) { return; }
        FieldFrame fr;
        fr.step = lastGoodStep;
        fr.time = units.timeToPhysical(lastGoodStep);
        fr.fields = {{"rho", {"kg/m^3", &rhoP}}, {"p", {"Pa", &pP}},
                     {"ux", {"m/s", &uxP}}, {"uy", {"m/s", &uyP}},
                     {"eps", {"1", &epsField}}, {"B", {"1", &BField}}};
        std::vector<double> x, y, d, fx, fy, tq;
        for (std::size_t p = 0; p < N; ++p)
        {
            x.push_back(c.particles[p].x);
            y.push_back(c.particles[p].y);
            d.push_back(c.particles[p].d);
            fx.push_back(units.forceToPhysical(sim.disks()[p].fx));
            fy.push_back(units.forceToPhysical(sim.disks()[p].fy));
            tq.push_back(units.torqueToPhysical(sim.disks()[p].torque));
        }
        fr.particles = {{"x", {"m", x}}, {"y", {"m", y}}, {"d", {"m", d}},
                        {"fx", {"N/m", fx}}, {"fy", {"N/m", fy}},
                        {"torque", {"N", tq}}};
        h5->write(fr);
    };

    SteadyState monitor(c.steadyWindow, c.steadyTolerance, 2);
    if (!runnerState.empty())
    {
        const nlohmann::json j = nlohmann::json::parse(runnerState);
        SteadyState::State st;
        st.history = j.at("history").get<std::vector<std::vector<double>>>();
        st.change = j.at("change").get<double>();
        st.previousChange = j.at("previousChange").get<double>();
        monitor.restore(st);
    }
    // JSON writes doubles with round-trip precision: restored bitwise
    auto checkpoint = [&]()
    {
        const SteadyState::State st = monitor.state();
        const nlohmann::json j = {{"history", st.history},
                                  {"change", st.change},
                                  {"previousChange", st.previousChange}};
        sim.writeCheckpoint(dir + "/checkpoint.bin", j.dump());
    };
    RunResult res;
    res.status = "maxSteps";
    std::string message;
    double Fx = 0.0, Fy = 0.0, uIn = 0.0, uOut = 0.0;
    const double cellsPerStep = double(s.grid.size());
    auto tLast = std::chrono::steady_clock::now();
    long stepsLast = restartStep;   // rates count this run's steps only
    double mlups = 0.0;
    // Outlet: the exact flux into the last column (Simulation::linkFlux).
    // A node's own momentum is not the flux where a wake crosses: at the
    // Zou-He outlet node it was up to 40 % below the inlet flux, time-
    // averaged, in the Table 1 runs, and at the last interior column -2
    // to +7 %.  The inlet stays the seed's node average: the flow entering
    // is smooth (the two agreed to 1e-7 in a test packing)
    const int xOut = s.grid.nx - 2;
    bool machWarned = false;

    while (sim.stepCount() < c.maxSteps)
    {
        const long todo = std::min<long>(c.checkInterval,
                                         c.maxSteps - sim.stepCount());
        for (long k = 0; k < todo - 1; ++k) { sim.step(); }
        sim.step(true);
        double fxl, fyl;
        sim.totalForce(fxl, fyl);
        Fx = units.forceToPhysical(fxl);
        Fy = units.forceToPhysical(fyl);
        // Mass flux over rho0 H: the superficial velocity at the reference
        // density (u = j / rho differs by O(drho) between inlet and outlet,
        // and in periodic runs drifts with the slow mass uptake of the
        // particle interiors, Simulation.hpp)
        uIn = units.velocityToPhysical(sim.columnFlux(0));
        uOut = units.velocityToPhysical(sim.linkFlux(xOut));

        const long badCell = firstNonFiniteCell(sim);
        const bool finite = std::isfinite(Fx) && std::isfinite(Fy)
            && std::isfinite(uIn) && badCell < 0;
        const std::size_t bad = badCell < 0 ? 0 : std::size_t(badCell);
        if (finite && !machWarned)
        {
            const double ma = maxSpeed(sim) / std::sqrt(D2Q9::cs2);
            if (ma > c.maxMach)
            {
                log << "Warning: Mach number " << ma << " > maxMach = "
                    << c.maxMach << " at step " << sim.stepCount()
                    << "; compressibility errors grow as Ma^2: lower tau or "
                       "give lattice.velocityEstimate\n";
                machWarned = true;
            }
        }
        if (!finite)
        {
            std::ostringstream os;
            os << "diverged at step " << sim.stepCount() << ", cell ("
               << bad % s.grid.nx << ", " << bad / s.grid.nx
               << "): non-finite density or velocity; fields of step "
               << lastGoodStep << " written. Lower tau or the pressure drop.";
            message = os.str();
            log << "Error: " << message << "\n";
            res.status = "diverged";
            break;
        }
        keepGood();
        const bool steady = monitor.feed({Fx, uIn});
        ts << sim.stepCount() << "," << units.timeToPhysical(sim.stepCount())
           << "," << Fx << "," << Fy << "," << uIn << "," << uOut << ","
           << monitor.change() << "\n";

        const auto now = std::chrono::steady_clock::now();
        const bool progress = c.progressInterval > 0
            && (sim.stepCount() - stepsLast >= c.progressInterval || steady);
        if (progress)
        {
            const double dtw =
                std::chrono::duration<double>(now - tLast).count();
            mlups = (sim.stepCount() - stepsLast) * cellsPerStep / dtw / 1e6;
            const double stepsPerS = mlups * 1e6 / cellsPerStep;
            const double checks = monitor.checksToSteady();
            const double left = double(c.maxSteps - sim.stepCount());
            const double etaSteps = checks >= 0
                ? std::min(left, checks * c.checkInterval) : left;
            log << "step " << sim.stepCount() << "  t = "
                << units.timeToPhysical(sim.stepCount()) << " s  F = " << Fx
                << " N/m  U_in = " << uIn << " m/s  change = "
                << monitor.change() << "  " << std::setprecision(4) << mlups
                << std::setprecision(6) << " MLUPS  ETA "
                << humanSeconds(etaSteps / stepsPerS)
                << (checks >= 0 && checks * c.checkInterval < left
                    ? " (steady)" : " (maxSteps)") << std::endl;
            tLast = now;
            stepsLast = sim.stepCount();
        }
        if (c.fieldsInterval > 0 && sim.stepCount() % c.fieldsInterval == 0)
        {
            writeFields();
        }
        if (c.checkpointInterval > 0
            && sim.stepCount() % c.checkpointInterval == 0)
        {
            checkpoint();
        }
        if (steady)
        {
            res.status = "steady";
            break;
        }
    }
    if (res.status != "diverged")
    {
        checkpoint();
    }
    if (c.fieldsInterval == 0 || lastGoodStep % c.fieldsInterval != 0
        || res.status == "diverged")
    {
        writeFields();
    }

    // Per-particle forces
    std::ofstream pf(dir + "/particleForces.csv");
    pf << "id,x_m,y_m,d_m,fx_N_per_m,fy_N_per_m,torque_N\n"
       << std::setprecision(10);
    for (std::size_t p = 0; p < N; ++p)
    {
        pf << p + 1 << "," << c.particles[p].x << "," << c.particles[p].y
           << "," << c.particles[p].d << ","
           << units.forceToPhysical(sim.disks()[p].fx) << ","
           << units.forceToPhysical(sim.disks()[p].fy) << ","
           << units.torqueToPhysical(sim.disks()[p].torque) << "\n";
    }

    const double wall = std::chrono::duration<double>
        (std::chrono::steady_clock::now() - wall0).count();
    const double AdP = c.lengthY * c.pressureDrop;
    const bool fluidOnly = periodicX && c.bodyForceOn == "fluid";
    // Pressure-gradient part.  With the body force on the fluid only, cell n
    // is driven by (1 - B_n) g (Eq. 14), so the part the solid takes is
    // g sum(B_n) h^2, not g times the disks' area (B < eps in partly covered
    // cells); otherwise the total would be biased by g sum(eps - B)
    double sumB = 0.0;
    for (std::size_t n = 0; n < s.grid.size(); ++n)
    {
        sumB += sim.B(n);
    }
    const double Fp =
        fluidOnly
      ? sumB * c.spacing * c.spacing * c.pressureDrop / c.lengthX
      : solidArea * c.pressureDrop / c.lengthX;
    const double Ftot = fluidOnly ? Fx + Fp : Fx;
    double uMean = 0.0;
    for (std::size_t n = 0; n < s.grid.size(); ++n)
    {
        uMean += sim.ux()[n] * sim.rho()[n];
    }
    uMean = units.velocityToPhysical(uMean / s.grid.size());
    const double nu = c.kinematicViscosity;
    const double Uref = periodicX ? uMean : uIn;

    nlohmann::json j;
    j["status"] = res.status;
    if (!message.empty()) { j["message"] = message; }
    j["steps"] = sim.stepCount();
    j["physicalTime_s"] = units.timeToPhysical(sim.stepCount());
    j["wallTime_s"] = wall;
    j["MLUPS"] = double(sim.stepCount() - restartStep) * cellsPerStep / wall / 1e6;
    j["lattice"] = {{"nx", s.grid.nx}, {"ny", s.grid.ny},
                    {"spacing_m", c.spacing}, {"dt_s", units.dt()},
                    {"tau", units.tau()}, {"collision", c.collision},
                    {"magicParameter", c.magicParameter},
                    {"tauLimitedBy", units.limitedBy()},
                    {"densityVariation", units.densityVariation()}};
    j["boundaryX"] = c.boundaryX;
    j["boundaryY"] = c.boundaryY;
    j["nParticles"] = N;
    j["hydrodynamicFactor"] = c.hydrodynamicFactor;
    j["meanDiameter_m"] = dMean;
    j["porosity"] = porosity;
    j["porosityLattice"] = porosityLattice;
    j["pressureDrop_Pa"] = c.pressureDrop;
    j["inletVelocity_m_s"] = uIn;
    j["outletVelocity_m_s"] = uOut;
    j["meanVelocity_m_s"] = uMean;
    j["particleForce_N_per_m"] = {Fx, Fy};
    j["totalForce_N_per_m"] = Ftot;
    j["AdP_N_per_m"] = AdP;
    j["forceBalance"] = AdP > 0 ? Ftot / AdP : 0.0;
    j["pressureForce_N_per_m"] = Fp;
    j["dragForce_N_per_m"] = Ftot - Fp;
    j["dragPerParticle_N_per_m"] = N > 0 ? (Ftot - Fp) / N : 0.0;
    j["reynoldsSuperficial"] = Uref * dMean / nu;
    j["reynoldsInterstitial"] =
        porosity > 0 ? Uref / porosity * dMean / nu : 0.0;
    res.summaryFile = dir + "/summary.json";
    std::ofstream(res.summaryFile) << j.dump(2) << "\n";

    res.steps = sim.stepCount();
    res.totalForce = Ftot;
    res.AdP = AdP;
    log << "Finished (" << res.status << ") after " << res.steps
        << " steps, " << humanSeconds(wall) << ": total force " << Ftot
        << " N/m, A dP = " << AdP << " N/m, ratio "
        << (AdP > 0 ? Ftot / AdP : 0.0) << "\nSummary: " << res.summaryFile
        << "\n";
    return res;
}

} // namespace lbm
