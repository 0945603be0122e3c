/*---------------------------------------------------------------------------*\
    dragCorrelations.hpp -- framework-free (never includes OpenFOAM), C++17

Description
    One pure function per published drag correlation.  Each takes the
    FlowState of one particle (interstitial slip, see dragConventions.hpp)
    and its coefficients, and returns K with F = K (u_f - u_p) on ONE
    particle in the law's own geometry:
      3D laws (sphere):  SchillerNaumann, WenYu, Ergun, Gidaspow,
                         HuilinGidaspow, KochHill, Beetstra, DiFelice
      2D laws (disk, per unit depth):  powerLaw (and proposed2D, its
                         instance with the seed paper's coefficients)
    K is computed in a form that stays finite at zero slip (drag
    coefficient times Reynolds number, as OpenFOAM's CdRe()), so F(0) = 0.

    The beta-type laws (WenYu, Ergun, Gidaspow, HuilinGidaspow, KochHill,
    Beetstra) give the momentum exchange coefficient beta per unit mixture
    volume, F_vol = beta (u_f - u_p); per particle K = beta V_p/(1 - alphaF).
    Like Di Felice's law they are 'drag' in the sense of Zhou et al. (2010)
    model A: the pressure-gradient (buoyancy) force V_p grad(p) is separate.
\*---------------------------------------------------------------------------*/
#pragma once

#include "dragConventions.hpp"

#include <algorithm>
#include <cmath>

namespace corr
{

// * * * * * * * * * * * * * Single-particle building blocks  * * * * * * * //

//- Schiller & Naumann (1933) Cd*Re of a single sphere: 24 (1 + 0.15 Re^0.687)
//  for Re < 1000, 0.44 Re above (Newton regime)
inline double schillerNaumannCdRe(double Re)
{
    return Re < 1000.0 ? 24.0*(1.0 + 0.15*std::pow(Re, 0.687)) : 0.44*Re;
}

//- Di Felice (1994) exponent chi(Re) of the voidage function eps^-chi
inline double diFeliceChi(double Re)
{
    const double x = 1.5 - std::log10(Re);
    return 3.7 - 0.65*std::exp(-0.5*x*x);
}

//- K of a beta-type law from beta [kg/(m3 s)]: K = beta V_p/(1 - alphaF)
inline double KFromBeta(double betaPerSolid, double d)
{
    // betaPerSolid = beta/(1 - alphaF), passed in that form so that the
    // dilute limit alphaF -> 1 stays finite
    return betaPerSolid*sphereVolume(d);
}

namespace detail
{
inline DragResult make(double K, const FlowState& s, double Re, double Cd, Geometry g)
{
    return DragResult{K, K*s.slip, Re, Cd, g};
}
constexpr double noCd = std::numeric_limits<double>::quiet_NaN();
}


// * * * * * * * * * * * * * * * * 3D laws * * * * * * * * * * * * * * * * * //

/*---------------------------------------------------------------------------*\
    SchillerNaumann: isolated sphere, porosity ignored.
    F = 1/2 rho w^2 (pi d^2/4) Cd,  Cd = 24/Re (1 + 0.15 Re^0.687) (Re < 1000),
    0.44 (Re >= 1000), Re = rho w d/mu (interstitial).  K = 3 pi mu d CdRe/24.
    Stokes limit: F -> 3 pi mu d w.  Valid for a single sphere, Re < 2e5.
    Schiller, L., Naumann, A. (1933). Z. Ver. Deutsch. Ing. 77:318-320.
\*---------------------------------------------------------------------------*/
inline DragResult schillerNaumann(const FlowState& s)
{
    const double Re = ReInterstitial(s);
    const double CdRe = schillerNaumannCdRe(Re);
    const double K = pi*s.mu*s.d*CdRe/8.0;
    return detail::make(K, s, Re, Re > 0.0 ? CdRe/Re : detail::noCd, Geometry::sphere);
}

/*---------------------------------------------------------------------------*\
    WenYu: beta = 3/4 Cd alphaF (1 - alphaF) rho w / d alphaF^-n,
    Cd = 24/Re_s (1 + 0.15 Re_s^0.687) (Re_s < 1000), 0.44 above,
    Re_s = alphaF rho w d/mu (superficial).  Per particle:
    K = beta V_p/(1 - alphaF) = (pi/8) mu d CdRe_s alphaF^-n.
    Valid for dilute beds, alphaF > 0.8 (Gidaspow 1994).
    Wen, C.Y., Yu, Y.H. (1966). Chem. Eng. Prog. Symp. Ser. 62:100-111;
    in the form of Gidaspow, D. (1994), Multiphase Flow and Fluidization,
    Academic Press, Eq. 5.87.
\*---------------------------------------------------------------------------*/
struct WenYuCoeffs
{
    double n = 2.65;    //!< voidage exponent
};

inline DragResult wenYu(const FlowState& s, const WenYuCoeffs& c = {})
{
    const double Re = ReSuperficial(s);
    const double CdRe = schillerNaumannCdRe(Re);
    const double K = pi/8.0*s.mu*s.d*CdRe*std::pow(s.alphaF, -c.n);
    return detail::make(K, s, Re, Re > 0.0 ? CdRe/Re : detail::noCd, Geometry::sphere);
}

/*---------------------------------------------------------------------------*\
    Ergun: beta = A (1 - alphaF)^2 mu/(alphaF d^2) + B (1 - alphaF) rho w/d,
    A = 150, B = 1.75 (interstitial w).  Per particle:
    K = V_p [A (1 - alphaF) mu/(alphaF d^2) + B rho w/d].
    Equivalent to Ergun's pressure drop dp/L = A mu (1-e)^2 U/(e^3 d^2)
    + B rho (1-e) U^2/(e^3 d) with U = alphaF w and beta w = alphaF dp/L.
    Valid for dense beds, alphaF < 0.8.  Reynolds number reported:
    Re_s = alphaF rho w d/mu.
    Ergun, S. (1952). Chem. Eng. Prog. 48(2):89-94; beta form of Gidaspow
    (1994) Eq. 5.86.
\*---------------------------------------------------------------------------*/
struct ErgunCoeffs
{
    double A = 150.0;   //!< viscous constant
    double B = 1.75;    //!< inertial constant
};

inline DragResult ergun(const FlowState& s, const ErgunCoeffs& c = {})
{
    const double betaPerSolid =
        c.A*(1.0 - s.alphaF)*s.mu/(s.alphaF*s.d*s.d) + c.B*s.rho*s.slip/s.d;
    return detail::make
    (
        KFromBeta(betaPerSolid, s.d), s, ReSuperficial(s), detail::noCd,
        Geometry::sphere
    );
}

/*---------------------------------------------------------------------------*\
    Gidaspow: Ergun for alphaF < alphaSwitch, WenYu for alphaF >= alphaSwitch
    (alphaSwitch = 0.8).  The two branches do not meet: K jumps at the switch
    (see HuilinGidaspow for a continuous blend).
    Gidaspow, D. (1994). Multiphase Flow and Fluidization, Academic Press.
\*---------------------------------------------------------------------------*/
struct GidaspowCoeffs
{
    double alphaSwitch = 0.8;   //!< porosity where Ergun hands over to WenYu
    ErgunCoeffs ergun;
    WenYuCoeffs wenYu;
};

inline DragResult gidaspow(const FlowState& s, const GidaspowCoeffs& c = {})
{
    return s.alphaF < c.alphaSwitch ? ergun(s, c.ergun) : wenYu(s, c.wenYu);
}

/*---------------------------------------------------------------------------*\
    HuilinGidaspow: beta = (1 - psi) beta_WenYu + psi beta_Ergun,
    psi = 1/2 + arctan(262.5 (alphaS - 0.2))/pi, alphaS = 1 - alphaF.
    Continuous everywhere; tends to Ergun in dense and WenYu in dilute beds.
    Lu Huilin, Gidaspow, D., Bouillard, J., Liu Wentie (2003).
    Chem. Eng. J. 95:1-13;  Lu Huilin, He Yurong, Gidaspow, D. (2003).
    Chem. Eng. Sci. 58:1197-1205.
\*---------------------------------------------------------------------------*/
struct HuilinGidaspowCoeffs
{
    double steepness = 262.5;   //!< slope of the arctan blend
    double alphaSSwitch = 0.2;  //!< solid fraction at the blend's centre
    ErgunCoeffs ergun;
    WenYuCoeffs wenYu;
};

//- Blending weight psi of the Ergun branch
inline double huilinGidaspowWeight(double alphaF, const HuilinGidaspowCoeffs& c = {})
{
    return 0.5 + std::atan(c.steepness*((1.0 - alphaF) - c.alphaSSwitch))/pi;
}

inline DragResult huilinGidaspow(const FlowState& s, const HuilinGidaspowCoeffs& c = {})
{
    const double psi = huilinGidaspowWeight(s.alphaF, c);
    const DragResult e = ergun(s, c.ergun);
    const DragResult w = wenYu(s, c.wenYu);
    return detail::make
    (
        (1.0 - psi)*w.K + psi*e.K, s, ReSuperficial(s), detail::noCd,
        Geometry::sphere
    );
}

/*---------------------------------------------------------------------------*\
    KochHill: beta = 18 mu alphaF^2 alphaS F / d^2,  F = F0(alphaS) +
    F3(alphaS) Re/2, Re = alphaF rho w d/mu (superficial, diameter based):
      F0 = (1 + 3 sqrt(phi/2) + 135/64 phi ln(phi) + 16.14 phi)
           / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3)      phi < 0.4
      F0 = 10 phi/alphaF^3                                   phi >= 0.4
      F3 = 0.0673 + 0.212 phi + 0.0232/alphaF^5
    with phi = alphaS = 1 - alphaF.  Per particle K = 3 pi mu d alphaF^2 F.
    Fitted to lattice-Boltzmann data for random arrays, Re < ~100.
    Hill, R.J., Koch, D.L., Ladd, A.J.C. (2001). J. Fluid Mech. 448:213-241
    and 448:243-278; Koch, D.L., Hill, R.J. (2001). Annu. Rev. Fluid Mech.
    33:619-647.  This is the single-branch form with the constant 16.14 used
    by CFDEMcoupling's KochHillDrag; Benyahia, Syamlal & O'Brien (2006),
    Powder Technol. 162:166-174, use 17.14 with a low-Re branch and a blend
    (3.5 % apart at alphaF = 0.8).
\*---------------------------------------------------------------------------*/
inline DragResult kochHill(const FlowState& s)
{
    const double phi = 1.0 - s.alphaF;
    const double Re = ReSuperficial(s);
    double F0 = 1.0;
    if (phi >= 0.4)
    {
        F0 = 10.0*phi/std::pow(s.alphaF, 3);
    }
    else if (phi > 0.0)
    {
        F0 = (1.0 + 3.0*std::sqrt(phi/2.0) + 135.0/64.0*phi*std::log(phi)
            + 16.14*phi)
           /(1.0 + 0.681*phi - 8.48*phi*phi + 8.16*phi*phi*phi);
    }
    const double F3 = 0.0673 + 0.212*phi + 0.0232/std::pow(s.alphaF, 5);
    const double F = F0 + 0.5*F3*Re;
    const double K = 3.0*pi*s.mu*s.d*s.alphaF*s.alphaF*F;
    return detail::make(K, s, Re, detail::noCd, Geometry::sphere);
}

/*---------------------------------------------------------------------------*\
    Beetstra: beta = 18 mu alphaF alphaS F / d^2, Re = alphaF rho w d/mu,
      F = 10 phi/alphaF^2 + alphaF^2 (1 + 1.5 sqrt(phi))
        + 0.413 Re/(24 alphaF^2) (1/alphaF + 3 alphaF phi + 8.4 Re^-0.343)
          / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2)),  phi = 1 - alphaF.
    Per particle K = 3 pi mu d alphaF F.  Fitted to lattice-Boltzmann data
    for monodisperse random arrays, 0.1 < phi < 0.6, Re < 1000.
    Beetstra, R., van der Hoef, M.A., Kuipers, J.A.M. (2007). AIChE J.
    53(2):489-501; van der Hoef, M.A., Beetstra, R., Kuipers,
    J.A.M. (2005). J. Fluid Mech. 528:233-254.  (Equation numbers differ
    between sources; the formula above is the one implemented.)
\*---------------------------------------------------------------------------*/
inline DragResult beetstra(const FlowState& s)
{
    const double phi = 1.0 - s.alphaF;
    const double e = s.alphaF;
    const double Re = ReSuperficial(s);
    double F = 10.0*phi/(e*e) + e*e*(1.0 + 1.5*std::sqrt(phi));
    if (Re > 0.0)
    {
        F += 0.413*Re/(24.0*e*e)*(1.0/e + 3.0*e*phi + 8.4*std::pow(Re, -0.343))
            /(1.0 + std::pow(10.0, 3.0*phi)*std::pow(Re, -0.5*(1.0 + 4.0*phi)));
    }
    const double K = 3.0*pi*s.mu*s.d*e*F;
    return detail::make(K, s, Re, detail::noCd, Geometry::sphere);
}

/*---------------------------------------------------------------------------*\
    DiFelice: F = 1/8 Cd rho pi d^2 alphaF^(2-chi) w^2 (= 1/2 rho U^2
    (pi d^2/4) Cd alphaF^-chi on the superficial U = alphaF w),
    Cd = (0.63 + 4.8/sqrt(Re))^2, Re = alphaF rho w d/mu (superficial),
    chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2).
    Valid for 1e-2 < Re < 1e4, all porosities (fitted on 0.4 < alphaF < 1).
    Di Felice, R. (1994). Int. J. Multiphase Flow 20(1):153-159, Eqs. 3, 11.

    seedPaperEvaluation: the evaluation printed in the seed paper's Table 1
    (Zhang et al., 2D DEM-LBM-IMB study; see validation/seedTable1/README.md):
    Cd = (0.63 + 4.8/Re)^2 (square root missing), Re = rho w d/mu on the
    interstitial w, force 1/8 Cd rho pi d^2 w^2 alphaF^(1-chi).
    Off by default; for reproducing the paper only.
\*---------------------------------------------------------------------------*/
struct DiFeliceCoeffs
{
    bool seedPaperEvaluation = false;
};

inline DragResult diFelice(const FlowState& s, const DiFeliceCoeffs& c = {})
{
    if (c.seedPaperEvaluation)
    {
        const double Re = ReInterstitial(s);
        if (Re <= 0.0)
        {
            // This form has no zero-slip limit: Cd w^2 -> (4.8 mu/(rho d))^2,
            // so |F| tends to a non-zero constant of undefined direction.
            // F(0) = 0 is returned by convention.
            return detail::make(0.0, s, 0.0, detail::noCd, Geometry::sphere);
        }
        const double Cd = std::pow(0.63 + 4.8/Re, 2);
        const double K =
            pi/8.0*Cd*s.rho*s.d*s.d*std::pow(s.alphaF, 1.0 - diFeliceChi(Re))
           *s.slip;
        return detail::make(K, s, Re, Cd, Geometry::sphere);
    }

    // K = pi/8 Cd rho d^2 alphaF^(2-chi) w, written with
    // Cd w = (0.63 sqrt(Re) + 4.8)^2 mu/(alphaF rho d) so that it stays
    // finite at w = 0, where chi -> 3.7
    const double Re = ReSuperficial(s);
    const double chi = Re > 0.0 ? diFeliceChi(Re) : 3.7;
    const double root = 0.63*std::sqrt(Re) + 4.8;
    const double K =
        pi/8.0*s.mu*s.d*root*root*std::pow(s.alphaF, 1.0 - chi);
    const double Cd = Re > 0.0 ? root*root/Re : detail::noCd;
    return detail::make(K, s, Re, Cd, Geometry::sphere);
}


// * * * * * * * * * * * * * * * * 2D laws * * * * * * * * * * * * * * * * * //

/*---------------------------------------------------------------------------*\
    powerLaw: 2D disk law, force per unit depth on one disk,
    F = 1/2 rho w^2 d Cd,  Cd = a alphaF^b Re^c,  Re = rho w d/mu
    (interstitial w).  K = 1/2 mu a alphaF^b Re^(1+c), finite at w = 0 for
    c >= -1 (checkPowerLawCoeffs rejects c < -1); for c = -1 the force
    F = a alphaF^b mu w/2 is Darcy-like and independent of d.
    The form fitted by the seed paper's Eq. 22-23, and written by dragFit.
\*---------------------------------------------------------------------------*/
struct PowerLawCoeffs
{
    double a;
    double b;
    double c;
};

//- The seed paper's proposed 2D law, Eq. 23: Cd = 28.2087 eps^-7.25 Re^-1
constexpr PowerLawCoeffs proposed2DCoeffs{28.2087, -7.25, -1.0};

//- Checks power-law coefficients once (at construction): a > 0, and
//  c >= -1, below which K = F/w is unbounded as the slip goes to zero (F
//  itself -> 0 for c > -2, but a semi-implicit coupling needs a finite K)
inline void checkPowerLawCoeffs(const PowerLawCoeffs& c, const std::string& law)
{
    std::ostringstream os;
    os.precision(10);
    if (!(c.a > 0.0) || !std::isfinite(c.a))
    {
        os << law << "Coeffs: a = " << c.a << " must be > 0 and finite";
        throw InvalidInput(os.str());
    }
    if (!std::isfinite(c.b))
    {
        os << law << "Coeffs: b = " << c.b << " must be finite";
        throw InvalidInput(os.str());
    }
    if (!(c.c >= -1.0) || !std::isfinite(c.c))
    {
        os << law << "Coeffs: c = " << c.c << " is outside its allowed range"
           << " [-1, inf): for c < -1 K is unbounded at zero slip";
        throw InvalidInput(os.str());
    }
}

inline DragResult powerLaw(const FlowState& s, const PowerLawCoeffs& c)
{
    const double Re = ReInterstitial(s);
    const double K = 0.5*s.mu*c.a*std::pow(s.alphaF, c.b)*std::pow(Re, 1.0 + c.c);
    return detail::make
    (
        K, s, Re, Re > 0.0 ? c.a*std::pow(s.alphaF, c.b)*std::pow(Re, c.c) : detail::noCd,
        Geometry::disk
    );
}

} // namespace corr
