// Choice of tau and dt from physical inputs (UnitConverter.hpp)
#include "io/UnitConverter.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace lbm
{

namespace
{

//- Refuse inputs outside their domains, in the order the user reads them
void checkInput(const PhysicalInput& in)
{
    if (!(in.h > 0.0) || !(in.rho > 0.0) || !(in.nu > 0.0))
    {
        throw std::invalid_argument
        (
            "spacing, density and viscosity must be > 0"
        );
    }
    if (in.pressureDrop < 0.0 || in.velocityEstimate < 0.0)
    {
        throw std::invalid_argument
        (
            "pressureDrop and velocityEstimate must be >= 0"
        );
    }
    if (in.tau)
    {
        if (!(*in.tau > 0.5))
        {
            throw std::invalid_argument("tau must be > 0.5");
        }
        return;
    }
    if (!(in.tauMax > 0.5))
    {
        throw std::invalid_argument("tauMax must be > 0.5");
    }
    if (!(in.maxDensityVariation > 0.0) || !(in.maxMach > 0.0))
    {
        throw std::invalid_argument
        (
            "maxDensityVariation and maxMach must be > 0"
        );
    }
}


struct TimeStep
{
    double dt;
    double tau;
    const char* limitedBy;
};


//- The imposed tau, or the largest dt that respects every bound
//  (UnitConverter.hpp)
TimeStep chooseTimeStep(const PhysicalInput& in)
{
    const double h2 = in.h * in.h;
    if (in.tau)
    {
        return {(*in.tau - 0.5) * h2 / (3.0 * in.nu), *in.tau, "tau (imposed)"};
    }
    TimeStep s{(in.tauMax - 0.5) * h2 / (3.0 * in.nu), 0.0, "tauMax"};
    if (in.pressureDrop > 0.0)
    {
        const double d = in.h
            * std::sqrt(in.maxDensityVariation * in.rho
                        / (3.0 * in.pressureDrop));
        if (d < s.dt)
        {
            s.dt = d;
            s.limitedBy = "maxDensityVariation";
        }
    }
    if (in.velocityEstimate > 0.0)
    {
        const double d =
            in.maxMach * in.h / (std::sqrt(3.0) * in.velocityEstimate);
        if (d < s.dt)
        {
            s.dt = d;
            s.limitedBy = "maxMach";
        }
    }
    s.tau = 0.5 + 3.0 * in.nu * s.dt / h2;
    return s;
}


//- Hard limits of the weakly-compressible scheme: refused
void checkHardLimits(double drhoRel, double mach)
{
    if (drhoRel > 0.1)
    {
        throw std::invalid_argument
        (
            "density variation dP/(rho cs^2) = " + std::to_string(drhoRel)
          + " > 0.1: compressibility error too large; lower tau"
        );
    }
    if (mach > 0.3)
    {
        throw std::invalid_argument
        (
            "Mach number " + std::to_string(mach) + " > 0.3; lower tau"
        );
    }
}


//- The user's bounds that an imposed tau breaks, and a marginal tau
std::vector<std::string> boundWarnings
(
    const PhysicalInput& in, double tau, double drhoRel, double mach
)
{
    std::vector<std::string> w;
    if (drhoRel > in.maxDensityVariation * (1.0 + 1e-12))
    {
        w.push_back
        (
            "density variation " + std::to_string(drhoRel)
          + " exceeds maxDensityVariation"
        );
    }
    if (mach > in.maxMach * (1.0 + 1e-12))
    {
        w.push_back("Mach number exceeds maxMach");
    }
    if (tau - 0.5 < 1e-2)
    {
        w.push_back
        (
            "tau - 1/2 = " + std::to_string(tau - 0.5)
          + " < 0.01: BGK is marginally stable and needs many steps; "
            "use TRT"
        );
    }
    if (tau > in.tauMax * (1.0 + 1e-12))
    {
        w.push_back
        (
            "tau exceeds tauMax: wall and IMB boundary positions drift "
            "with tau (BGK)"
        );
    }
    return w;
}

} // namespace


UnitConverter::UnitConverter(const PhysicalInput& in)
:
    h_(in.h),
    rho_(in.rho)
{
    checkInput(in);
    const TimeStep s = chooseTimeStep(in);
    dt_ = s.dt;
    tau_ = s.tau;
    limitedBy_ = s.limitedBy;
    const double h2 = in.h * in.h;
    drhoRel_ = 3.0 * in.pressureDrop * dt_ * dt_ / (in.rho * h2);
    mach_ = std::sqrt(3.0) * in.velocityEstimate * dt_ / in.h;
    checkHardLimits(drhoRel_, mach_);
    warnings_ = boundWarnings(in, tau_, drhoRel_, mach_);
}


double UnitConverter::pressureToLatticeDensity(double dp) const
{
    // p = cs^2 rho with cs^2 = (1/3)(h/dt)^2 physically
    return 3.0 * dp * dt_ * dt_ / (rho_ * h_ * h_);
}


double UnitConverter::forceDensityToLattice(double g) const
{
    return g * dt_ * dt_ / (rho_ * h_);
}


double UnitConverter::forceToPhysical(double f) const
{
    // Lattice force = momentum per step in rho h^2 (h/dt) units per depth
    return f * rho_ * h_ * h_ * h_ / (dt_ * dt_);
}


double UnitConverter::torqueToPhysical(double t) const
{
    return forceToPhysical(t) * h_;
}


std::string UnitConverter::report() const
{
    std::ostringstream os;
    os.precision(6);
    os << "Lattice units: h = " << h_ << " m, dt = " << dt_
       << " s, tau = " << tau_ << " (set by " << limitedBy_ << ")\n"
       << "  expected density variation dP/(rho cs^2) = " << drhoRel_
       << " (relative velocity error of the same order)\n";
    if (mach_ > 0.0)
    {
        os << "  Mach number of the velocity estimate = " << mach_
           << " (stress error ~ Ma^2 = " << mach_ * mach_ << ")\n";
    }
    for (const std::string& w : warnings_)
    {
        os << "  Warning: " << w << "\n";
    }
    return os.str();
}

} // namespace lbm
