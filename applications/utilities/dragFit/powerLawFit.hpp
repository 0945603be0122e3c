/*---------------------------------------------------------------------------*\
    powerLawFit.hpp -- least-squares fit of the 2D power-law drag
    C_D = a eps^b Re^c in log space (header-only, C++17, Eigen, Boost.Math)

Description
    ln C_D = ln a + b ln eps + c ln Re, fitted by linear least squares
    (column-pivoted QR, Eigen) either with c free or with c fixed (the seed
    paper's Eq. 23 fixes c = -1).  Reports the coefficients, their standard
    errors and 95 % confidence intervals (Student t with n - p degrees of
    freedom, Boost.Math), R^2 of ln C_D and of C_D itself, and the
    residuals.  Data points come from resolved simulations as
        C_D = F/(1/2 rho u^2 d),  Re = rho u d/mu
    with F the drag per unit depth on one disk and u the interstitial
    velocity (the form of src/correlations powerLaw and the seed's Eq. 22).
\*---------------------------------------------------------------------------*/
#pragma once

#include <Eigen/Dense>
#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dragFit
{

//- One observation
struct FitPoint
{
    double alphaF;  //!< porosity, (0, 1]
    double Re;      //!< rho u d/mu, > 0
    double Cd;      //!< F/(1/2 rho u^2 d), > 0
};

//- A fitted coefficient with its uncertainty
struct Estimate
{
    double value = 0;
    double stdError = 0;    //!< of the regression parameter (ln a for a)
    double ciLow = 0;       //!< 95 % confidence interval of value
    double ciHigh = 0;
    bool fixed = false;     //!< held fixed, not fitted
};

struct PowerLawFit
{
    Estimate a, b, c;
    std::size_t n = 0;          //!< points
    std::size_t dof = 0;        //!< n - fitted parameters
    double r2Log = 0;           //!< R^2 of ln C_D
    double r2Linear = 0;        //!< R^2 of C_D
    double rmsLog = 0;          //!< rms residual of ln C_D
    std::vector<double> residualLog;    //!< ln C_D - fitted, per point
};

//- C_D of a power law at a point
inline double powerLawCd(double a, double b, double c, double alphaF, double Re)
{
    return a*std::pow(alphaF, b)*std::pow(Re, c);
}

namespace detail
{

//- invalid_argument unless there are more than p points, all valid
inline void checkPoints(const std::vector<FitPoint>& pts, int p)
{
    const std::size_t n = pts.size();
    if (n < static_cast<std::size_t>(p) + 1)
    {
        throw std::invalid_argument
        (
            "dragFit: " + std::to_string(n) + " points cannot fit "
          + std::to_string(p) + " parameters with an error estimate (need "
          + std::to_string(p + 1) + ")"
        );
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const FitPoint& q = pts[i];
        if (!(q.alphaF > 0 && q.alphaF <= 1) || !(q.Re > 0) || !(q.Cd > 0)
         || !std::isfinite(q.Re) || !std::isfinite(q.Cd))
        {
            throw std::invalid_argument
            (
                "dragFit: point " + std::to_string(i + 1)
              + " needs 0 < alphaF <= 1, Re > 0 and Cd > 0 (finite)"
            );
        }
    }
}

//- The linear model in log space: y = X beta, columns 1, ln eps (, ln Re);
//  with fixedC, y = ln C_D - c ln Re
inline void logDesign
(
    const std::vector<FitPoint>& pts, std::optional<double> fixedC,
    Eigen::MatrixXd& X, Eigen::VectorXd& y, Eigen::VectorXd& lnCd
)
{
    const std::size_t n = pts.size();
    X.resize(n, fixedC ? 2 : 3);
    y.resize(n);
    lnCd.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const FitPoint& q = pts[i];
        lnCd(i) = std::log(q.Cd);
        X(i, 0) = 1.0;
        X(i, 1) = std::log(q.alphaF);
        if (fixedC)
        {
            y(i) = lnCd(i) - *fixedC*std::log(q.Re);
        }
        else
        {
            X(i, 2) = std::log(q.Re);
            y(i) = lnCd(i);
        }
    }
}

//- R^2 of the fitted C_D itself (not of its log)
inline double r2OnCd(const PowerLawFit& fit, const std::vector<FitPoint>& pts)
{
    const std::size_t n = pts.size();
    double ssr = 0, sst = 0, meanCd = 0;
    for (const FitPoint& q : pts)
    {
        meanCd += q.Cd/n;
    }
    for (const FitPoint& q : pts)
    {
        const double pred =
            powerLawCd(fit.a.value, fit.b.value, fit.c.value, q.alphaF, q.Re);
        ssr += (q.Cd - pred)*(q.Cd - pred);
        sst += (q.Cd - meanCd)*(q.Cd - meanCd);
    }
    return 1.0 - ssr/sst;
}

} // namespace detail


//- Fits C_D = a eps^b Re^c; fixedC set: c held at that value
inline PowerLawFit fitPowerLaw
(
    const std::vector<FitPoint>& pts,
    std::optional<double> fixedC = std::nullopt
)
{
    const int p = fixedC ? 2 : 3;
    const std::size_t n = pts.size();
    detail::checkPoints(pts, p);
    Eigen::MatrixXd X;
    Eigen::VectorXd y, lnCd;
    detail::logDesign(pts, fixedC, X, y, lnCd);

    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    if (qr.rank() < p)
    {
        throw std::invalid_argument
        (
            "dragFit: the points do not determine the fit (rank "
          + std::to_string(qr.rank()) + " < " + std::to_string(p)
          + "): vary porosity" + std::string(fixedC ? "" : " and Reynolds number")
        );
    }
    const Eigen::VectorXd beta = qr.solve(y);
    const Eigen::VectorXd resid = y - X*beta;   // = ln C_D - fitted ln C_D

    PowerLawFit fit;
    fit.n = n;
    fit.dof = n - p;
    const double s2 = resid.squaredNorm()/fit.dof;
    const Eigen::MatrixXd cov =
        s2*(X.transpose()*X).inverse();
    const double t =
        fit.dof > 0
      ? boost::math::quantile
        (
            boost::math::complement(boost::math::students_t(double(fit.dof)), 0.025)
        )
      : std::nan("");

    auto estimate = [&](int k, bool logScale)
    {
        Estimate e;
        e.stdError = std::sqrt(cov(k, k));
        const double lo = beta(k) - t*e.stdError, hi = beta(k) + t*e.stdError;
        e.value = logScale ? std::exp(beta(k)) : beta(k);
        e.ciLow = logScale ? std::exp(lo) : lo;
        e.ciHigh = logScale ? std::exp(hi) : hi;
        return e;
    };
    fit.a = estimate(0, true);
    fit.b = estimate(1, false);
    if (fixedC)
    {
        fit.c.value = fit.c.ciLow = fit.c.ciHigh = *fixedC;
        fit.c.fixed = true;
    }
    else
    {
        fit.c = estimate(2, false);
    }

    // R^2 on ln C_D (not on the transformed y of the fixed-c fit), and on C_D
    const double meanLn = lnCd.mean();
    fit.r2Log = 1.0 - resid.squaredNorm()/(lnCd.array() - meanLn).square().sum();
    fit.r2Linear = detail::r2OnCd(fit, pts);
    fit.rmsLog = std::sqrt(resid.squaredNorm()/n);
    fit.residualLog.assign(resid.data(), resid.data() + n);
    return fit;
}

} // namespace dragFit
