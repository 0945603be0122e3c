/*---------------------------------------------------------------------------*\
    TestDragCorrelations.cpp -- unit tests of src/correlations/dragCorrelations.hpp
    and dragConventions.hpp (framework-free).

    Reference numbers: independent hand calculations by
    tests/reference/dragReferenceValues.py (kept with the test as a comment block at the
    end of this file), written from the ORIGINAL published formulas, not from
    the C++.  Each law there computes the force on one particle F [N] (3D) or
    per unit depth [N/m] (2D) and K = F/w.

    Tolerance of the hand-calculation checks: relative 1e-9.  The Python and
    the C++ evaluate the same closed forms in double precision but in
    different algebraic arrangements (e.g. Ergun via the pressure drop and
    beta w = eps dp/L, Wen-Yu via beta V_p/(1 - eps)); such rearrangements
    differ by a few ulp (~1e-15 relative), and the references are printed
    with 13 significant digits.  1e-9 leaves a wide margin for that while any
    wrong coefficient, exponent or velocity convention (>= 1e-4 relative)
    fails.

    States used (water, d = 2 mm unless noted; w = interstitial slip):
      P1  eps = 0.80, w = 1.6 mm/s   (Re = 3.2, Re_s = 2.56)
      P2  eps = 0.50, w = 0.05 m/s   (Re = 100, Re_s = 50)   dense/high Re
      P3  eps = 0.90, w = 1.0 m/s    (Re = 2000, Re_s = 1800) Newton regime
      P4  eps = 0.75, w = 0.02 m/s   (Re = 40, Re_s = 30)
\*---------------------------------------------------------------------------*/

#include "dragLaws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace
{

constexpr double rhoW = 1000.0;
constexpr double muW = 1e-3;
constexpr double d2 = 2e-3;
constexpr double relTol = 1e-9;     // see file header

const corr::FlowState P1{0.80, 1.6e-3, d2, rhoW, muW};
const corr::FlowState P2{0.50, 0.05, d2, rhoW, muW};
const corr::FlowState P3{0.90, 1.0, d2, rhoW, muW};
const corr::FlowState P4{0.75, 0.02, d2, rhoW, muW};

corr::FlowState withAlpha(corr::FlowState s, double a) { s.alphaF = a; return s; }
corr::FlowState withSlip(corr::FlowState s, double w) { s.slip = w; return s; }

double stokesK(const corr::FlowState& s) { return 3.0*corr::pi*s.mu*s.d; }

//- Every law of the header as a function of the state (native geometry)
struct NamedLaw
{
    std::string name;
    std::function<corr::DragResult(const corr::FlowState&)> f;
    bool porosityDependent;
};

std::vector<NamedLaw> allLaws()
{
    return
    {
        {"SchillerNaumann", [](const corr::FlowState& s) { return corr::schillerNaumann(s); }, false},
        {"WenYu", [](const corr::FlowState& s) { return corr::wenYu(s); }, true},
        {"Ergun", [](const corr::FlowState& s) { return corr::ergun(s); }, true},
        {"Gidaspow", [](const corr::FlowState& s) { return corr::gidaspow(s); }, true},
        {"HuilinGidaspow", [](const corr::FlowState& s) { return corr::huilinGidaspow(s); }, true},
        {"KochHill", [](const corr::FlowState& s) { return corr::kochHill(s); }, true},
        {"Beetstra", [](const corr::FlowState& s) { return corr::beetstra(s); }, true},
        {"DiFelice", [](const corr::FlowState& s) { return corr::diFelice(s); }, true},
        {"DiFeliceSeed", [](const corr::FlowState& s)
            { return corr::diFelice(s, corr::DiFeliceCoeffs{true}); }, true},
        {"proposed2D", [](const corr::FlowState& s)
            { return corr::powerLaw(s, corr::proposed2DCoeffs); }, true},
    };
}

} // namespace


// * * * * * * * * * * * * * * * SchillerNaumann * * * * * * * * * * * * * * //

TEST(SchillerNaumann, matchesHandCalculation_P1P2P3)
{
    // F = Cd 1/2 rho w^2 pi d^2/4, Cd = 24/Re (1 + 0.15 Re^0.687), 0.44 for
    // Re >= 1000: Schiller & Naumann (1933), Z. Ver. Dtsch. Ing. 77:318, Eq. for Cd
    EXPECT_NEAR(corr::schillerNaumann(P1).K, 2.513636710770e-05, relTol*2.5e-05);
    EXPECT_NEAR(corr::schillerNaumann(P2).K, 8.574435938698e-05, relTol*8.6e-05);
    // Re = 2000: Newton regime Cd = 0.44
    EXPECT_NEAR(corr::schillerNaumann(P3).K, 6.911503837898e-04, relTol*6.9e-04);
    EXPECT_EQ(corr::schillerNaumann(P1).geometry, corr::Geometry::sphere);
}

TEST(SchillerNaumann, stokesLimit_atLowRe)
{
    // Re = 1e-12: the correction 0.15 Re^0.687 is 8.5e-10, so K/(3 pi mu d)
    // must be 1 within 1e-8 (Stokes 1851: F = 3 pi mu d U)
    const corr::FlowState s{1.0, 1e-15, 1e-3, 1000.0, 1e-3};
    EXPECT_NEAR(corr::schillerNaumann(s).K/stokesK(s), 1.0, 1e-8);
    // and at Re = 0.1 the first correction is visible: 1 + 0.15 Re^0.687
    const corr::FlowState s2{1.0, 1e-4, 1e-3, 1000.0, 1e-3};
    EXPECT_NEAR(corr::schillerNaumann(s2).K/stokesK(s2), 1.0 + 0.15*std::pow(0.1, 0.687), 1e-12);
}

TEST(SchillerNaumann, independentOfPorosity_isolatedSphere)
{
    // isolated-sphere law: the porosity must not enter (exact)
    EXPECT_DOUBLE_EQ(corr::schillerNaumann(withAlpha(P1, 0.4)).K, corr::schillerNaumann(withAlpha(P1, 1.0)).K);
}

TEST(SchillerNaumann, effectiveCdEqualsSchillerNaumannCd_P1)
{
    // Cd at Re = 3.2: 24/3.2 (1 + 0.15 3.2^0.687) = 10.00144269140845 (hand)
    const corr::DragResult r = corr::schillerNaumann(P1);
    EXPECT_NEAR(corr::effectiveCd(r, P1), 10.00144269140845, 1e-9*10.0);
    EXPECT_NEAR(r.Cd, 10.00144269140845, 1e-9*10.0);
    EXPECT_NEAR(r.Re, 3.2, 1e-12);
}


// * * * * * * * * * * * * * * * * * WenYu * * * * * * * * * * * * * * * * * //

TEST(WenYu, matchesHandCalculation_P1P2P3)
{
    // beta = 3/4 Cd eps (1-eps) rho w/d eps^-2.65, Cd = 24/Re_s (1 + 0.15 Re_s^0.687),
    // Re_s = eps rho d w/mu; F = beta w V_p/(1-eps): Wen & Yu (1966) Chem. Eng.
    // Prog. Symp. Ser. 62:100, in Gidaspow (1994) Multiphase Flow and Fluidization, Eq. 5.87
    EXPECT_NEAR(corr::wenYu(P1).K, 4.379202386740e-05, relTol*4.4e-05);
    EXPECT_NEAR(corr::wenYu(P2).K, 3.791165040287e-04, relTol*3.8e-04);
    // Re_s = 1800 > 1000: Cd = 0.44
    EXPECT_NEAR(corr::wenYu(P3).K, 8.223797596168e-04, relTol*8.2e-04);
}

TEST(WenYu, equalsSchillerNaumann_atAlphaF1)
{
    // eps = 1: eps^-2.65 = 1 and Re_s = Re, so Wen-Yu is Schiller-Naumann (exact
    // up to rounding; 1e-12 relative)
    for (double w : {1e-6, 1.6e-3, 0.05, 0.3, 1.0})
    {
        const corr::FlowState s{1.0, w, d2, rhoW, muW};
        EXPECT_NEAR(corr::wenYu(s).K, corr::schillerNaumann(s).K, 1e-12*corr::schillerNaumann(s).K) << "w=" << w;
    }
}

TEST(WenYu, exponentCoefficient_scalesAsPowerOfPorosity)
{
    // K is proportional to eps^-n at fixed Re_s: K(n=3)/K(n=2.65) = eps^-(0.35)
    const double r = corr::wenYu(P1, corr::WenYuCoeffs{3.0}).K/corr::wenYu(P1).K;
    EXPECT_NEAR(r, std::pow(0.8, -0.35), 1e-12);
}


// * * * * * * * * * * * * * * * * * Ergun  * * * * * * * * * * * * * * * * * //

TEST(Ergun, matchesHandCalculation_P1P2P4)
{
    // dp/L = 150 mu (1-e)^2 U/(e^3 d^2) + 1.75 rho (1-e) U^2/(e^3 d), U = e w:
    // Ergun (1952) Chem. Eng. Prog. 48(2):89, Eq. 1; per particle F = eps dp/L V_p/(1-eps)
    // (beta w = eps dp/L, Gidaspow 1994 Eq. 5.86)
    EXPECT_NEAR(corr::ergun(P1).K, 4.513421445657e-05, relTol*4.5e-05);
    EXPECT_NEAR(corr::ergun(P2).K, 3.403392041389e-04, relTol*3.4e-04);
    EXPECT_NEAR(corr::ergun(P4).K, 1.256637061436e-04, relTol*1.3e-04);
}

TEST(Ergun, fixedBedForceBalance_sumOfDragEqualsEpsTimesPressureDrop)
{
    // In a fixed bed of n = (1-eps)/V_p particles per unit volume the drag
    // (without the pressure-gradient force) balances eps dp/L; Ergun's dp/L
    // computed here directly (hand formula, Ergun 1952 Eq. 1)
    const corr::FlowState s = P4;
    const double U = s.alphaF*s.slip, e = s.alphaF;
    const double dpdx = 150.0*s.mu*(1-e)*(1-e)*U/(e*e*e*s.d*s.d) + 1.75*s.rho*(1-e)*U*U/(e*e*e*s.d);
    const double n = (1 - e)/corr::sphereVolume(s.d);
    EXPECT_NEAR(n*corr::ergun(s).force, e*dpdx, 1e-12*e*dpdx);
}


// * * * * * * * * * * * * * * * * Gidaspow * * * * * * * * * * * * * * * * //

TEST(Gidaspow, matchesHandCalculation_P1P2P4)
{
    // Gidaspow (1994), Multiphase Flow and Fluidization, Eqs. 5.86-5.87:
    // Ergun for eps < 0.8, Wen-Yu for eps >= 0.8
    EXPECT_NEAR(corr::gidaspow(P1).K, 4.379202386740e-05, relTol*4.4e-05);   // eps = 0.8: WenYu
    EXPECT_NEAR(corr::gidaspow(P2).K, 3.403392041389e-04, relTol*3.4e-04);   // Ergun
    EXPECT_NEAR(corr::gidaspow(P4).K, 1.256637061436e-04, relTol*1.3e-04);   // Ergun
}

TEST(Gidaspow, jumpsAtSwitch_defaultAlphaSwitch)
{
    // Documented discontinuity: just below 0.8 Gidaspow is Ergun, at/above it is
    // Wen-Yu; at P1's slip the hand values are Ergun 4.513421445657e-05 and
    // WenYu 4.379202386740e-05 (3.0 % apart), so the jump must be there.
    const double below = corr::gidaspow(withAlpha(P1, 0.8 - 1e-12)).K;
    const double above = corr::gidaspow(withAlpha(P1, 0.8)).K;
    EXPECT_NEAR(below, 4.513421445657e-05, 1e-9*4.5e-05);  // 1e-12 porosity shift: << 1e-9
    EXPECT_NEAR(above, 4.379202386740e-05, 1e-9*4.4e-05);
    EXPECT_GT(std::abs(below - above)/above, 0.02);
    EXPECT_DOUBLE_EQ(below, corr::ergun(withAlpha(P1, 0.8 - 1e-12)).K);
    EXPECT_DOUBLE_EQ(above, corr::wenYu(withAlpha(P1, 0.8)).K);
}

TEST(Gidaspow, nonDefaultAlphaSwitch_movesTheJump)
{
    corr::GidaspowCoeffs c;
    c.alphaSwitch = 0.7;
    // eps = 0.75 is now on the Wen-Yu side, 0.69 on the Ergun side
    EXPECT_DOUBLE_EQ(corr::gidaspow(P4, c).K, corr::wenYu(P4).K);
    EXPECT_NEAR(corr::gidaspow(P4, c).K, 1.030999379072e-04, relTol*1.0e-04);  // hand WenYu at P4
    EXPECT_DOUBLE_EQ(corr::gidaspow(withAlpha(P4, 0.69), c).K, corr::ergun(withAlpha(P4, 0.69)).K);
    // and 0.8 is no longer a jump: both sides Wen-Yu, continuous to 1e-9 relative
    const double lo = corr::gidaspow(withAlpha(P1, 0.8 - 1e-12), c).K;
    const double hi = corr::gidaspow(withAlpha(P1, 0.8 + 1e-12), c).K;
    EXPECT_NEAR(lo, hi, 1e-9*hi);
    // the jump is now at 0.7
    const double lo7 = corr::gidaspow(withAlpha(P1, 0.7 - 1e-12), c).K;
    const double hi7 = corr::gidaspow(withAlpha(P1, 0.7), c).K;
    EXPECT_GT(std::abs(lo7 - hi7)/hi7, 0.02);
}


// * * * * * * * * * * * * * * * HuilinGidaspow * * * * * * * * * * * * * * * //

TEST(HuilinGidaspow, matchesHandCalculation_P1P2P4)
{
    // beta = (1-phi) beta_WenYu + phi beta_Ergun, phi = 1/2 + arctan(150*1.75 (eps_s - 0.2))/pi:
    // Lu Huilin, Gidaspow, Bouillard, Liu Wentie (2003) Chem. Eng. J. 95:1-13, Eqs. in Table 1
    EXPECT_NEAR(corr::huilinGidaspow(P1).K, 4.446311916199e-05, relTol*4.4e-05);
    EXPECT_NEAR(corr::huilinGidaspow(P2).K, 3.404959347361e-04, relTol*3.4e-04);
    EXPECT_NEAR(corr::huilinGidaspow(P4).K, 1.251175407311e-04, relTol*1.3e-04);
}

TEST(HuilinGidaspow, continuous_atGidaspowSwitch)
{
    // dK/deps is finite; 1e-9 porosity step changes K by ~ 262.5e-9/pi * 3 % ~ 3e-9
    // relative, far inside the required 1e-6
    for (const corr::FlowState& s : {P1, P2, P3})
    {
        const double lo = corr::huilinGidaspow(withAlpha(s, 0.8 - 1e-9)).K;
        const double hi = corr::huilinGidaspow(withAlpha(s, 0.8 + 1e-9)).K;
        EXPECT_NEAR(lo, hi, 1e-6*hi) << "slip " << s.slip;
    }
}

TEST(HuilinGidaspow, tendsToErgun_denseAndWenYu_dilute)
{
    // Weight of the far branch = 1/2 - arctan(262.5 |eps_s - 0.2|)/pi <= 1/(pi 262.5 |eps_s - 0.2|)
    // (arctan x >= pi/2 - 1/x): at eps = 0.4 that is 0.00303, at eps = 0.99 0.00638.
    for (double w : {1.6e-3, 0.05})
    {
        const corr::FlowState dense = withSlip(withAlpha(P1, 0.4), w);
        const double ke = corr::ergun(dense).K, kw = corr::wenYu(dense).K;
        EXPECT_NEAR(corr::huilinGidaspow(dense).K, ke, 1.0/(corr::pi*262.5*0.4)*std::abs(kw - ke));
        EXPECT_NEAR(corr::huilinGidaspow(dense).K, ke, 0.01*ke);

        const corr::FlowState dilute = withSlip(withAlpha(P1, 0.99), w);
        const double ke2 = corr::ergun(dilute).K, kw2 = corr::wenYu(dilute).K;
        EXPECT_NEAR(corr::huilinGidaspow(dilute).K, kw2, 1.0/(corr::pi*262.5*0.19)*std::abs(kw2 - ke2));
    }
    // and the weight itself: psi(eps = 0.8) = 1/2 exactly
    EXPECT_NEAR(corr::huilinGidaspowWeight(0.8), 0.5, 1e-12);
}


// * * * * * * * * * * * * * * * * KochHill * * * * * * * * * * * * * * * * * //

TEST(KochHill, matchesHandCalculation_P1P2P4)
{
    // beta = 18 mu eps^2 phi (F0 + F3 Re_a)/d^2, Re_a = eps rho w (d/2)/mu, F0, F3 of
    // Hill, Koch & Ladd (2001) J. Fluid Mech. 448:243, in the single-branch form
    // with 16.14 of CFDEMcoupling's KochHillDrag (F1 term neglected); Benyahia et
    // al. (2006) use 17.14 and a blend: the hand value shares that modelling choice
    EXPECT_NEAR(corr::kochHill(P1).K, 6.571224283359e-05, relTol*6.6e-05);
    EXPECT_NEAR(corr::kochHill(P2).K, 2.963739239488e-04, relTol*3.0e-04);   // phi >= 0.4 branch
    EXPECT_NEAR(corr::kochHill(P4).K, 1.087686242099e-04, relTol*1.1e-04);
}

TEST(KochHill, stokesLimit_asPhiAndReToZero)
{
    // eps = 1 exactly: F0 = 1 and Re -> 0, so K = 3 pi mu d (Stokes); Re = 1e-12
    // contributes F3 Re/2 ~ 5e-14: tolerance 1e-10
    const corr::FlowState s{1.0, 1e-15, 1e-3, 1000.0, 1e-3};
    EXPECT_NEAR(corr::kochHill(s).K/stokesK(s), 1.0, 1e-10);
    // phi = 1e-8: Brinkman's leading correction 1 + 3 sqrt(phi/2) = 1 + 2.12e-4;
    // next terms (135/64 phi ln phi, 16.14 phi, eps^2) are < 1e-6
    const corr::FlowState s2{1.0 - 1e-8, 1e-15, 1e-3, 1000.0, 1e-3};
    EXPECT_NEAR(corr::kochHill(s2).K/stokesK(s2), 1.0 + 3.0*std::sqrt(0.5e-8), 1e-6);
}


// * * * * * * * * * * * * * * * * Beetstra * * * * * * * * * * * * * * * * * //

TEST(Beetstra, matchesHandCalculation_P1P2P4)
{
    // beta = 18 mu eps phi F/d^2, F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
    // + 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343)/(1 + 10^(3 phi) Re^(-(1+4 phi)/2)),
    // Re = eps rho w d/mu: Beetstra, van der Hoef & Kuipers (2007) AIChE J. 53:489, Eq. 12
    EXPECT_NEAR(corr::beetstra(P1).K, 6.624397879242e-05, relTol*6.6e-05);
    EXPECT_NEAR(corr::beetstra(P2).K, 3.405975018446e-04, relTol*3.4e-04);
    EXPECT_NEAR(corr::beetstra(P4).K, 1.260464667216e-04, relTol*1.3e-04);
}

TEST(Beetstra, stokesLimit_asPhiAndReToZero)
{
    // eps = 1, Re = 1e-12: F = 1 + O(Re^1.16): K/(3 pi mu d) = 1 within 1e-10
    const corr::FlowState s{1.0, 1e-15, 1e-3, 1000.0, 1e-3};
    EXPECT_NEAR(corr::beetstra(s).K/stokesK(s), 1.0, 1e-10);
    // phi = 1e-8: eps F = 1 + 1.5 sqrt(phi) + O(phi) = 1 + 1.5e-4, O(phi) terms ~ 1e-7
    const corr::FlowState s2{1.0 - 1e-8, 1e-15, 1e-3, 1000.0, 1e-3};
    EXPECT_NEAR(corr::beetstra(s2).K/stokesK(s2), 1.0 + 1.5e-4, 1e-6);
}


// * * * * * * * * * * * * * * * * DiFelice * * * * * * * * * * * * * * * * * //

TEST(DiFelice, matchesHandCalculation_P1P2P3)
{
    // F = Cd 1/2 rho U^2 (pi d^2/4) eps^-chi on the superficial U = eps w,
    // Cd = (0.63 + 4.8/sqrt(Re))^2, Re = rho d U/mu, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2):
    // Di Felice (1994) Int. J. Multiphase Flow 20(1):153, Eqs. 3 and 11
    EXPECT_NEAR(corr::diFelice(P1).K, 4.467762293355e-05, relTol*4.5e-05);
    EXPECT_NEAR(corr::diFelice(P2).K, 2.810399062120e-04, relTol*2.8e-04);
    EXPECT_NEAR(corr::diFelice(P3).K, 1.022521402176e-03, relTol*1.0e-03);
}

TEST(DiFelice, seedPaperEvaluation_matchesHandCalculation_P1P2P3)
{
    // Seed paper's Table 1 evaluation, recovered in validation/seedTable1/README.md:
    // F = 1/8 Cd rho pi d^2 w^2 eps^(1-chi), Cd = (0.63 + 4.8/Re)^2 (no sqrt),
    // Re = rho d w/mu (interstitial)
    const corr::DiFeliceCoeffs seed{true};
    EXPECT_NEAR(corr::diFelice(P1, seed).K, 1.906571341768e-05, relTol*1.9e-05);
    EXPECT_NEAR(corr::diFelice(P2, seed).K, 1.576349568456e-04, relTol*1.6e-04);
    EXPECT_NEAR(corr::diFelice(P3, seed).K, 8.237088906117e-04, relTol*8.2e-04);
    // and it is NOT Di Felice's law: at P1 it is 0.43 of it
    EXPECT_LT(corr::diFelice(P1, seed).K, 0.5*corr::diFelice(P1).K);
}

TEST(DiFelice, seedPaperEvaluation_forceDecreasesWithSlip_atDenseLowRe)
{
    // A property of the seed's formula, not of Di Felice (1994): without the sqrt,
    // Cd w^2 -> const at low Re, so the falling voidage exponent chi(Re) wins.
    // Hand (refvalues.py): at eps = 0.4, d = 2 mm, F decreases for 0.025 < Re < 0.19.
    const corr::DiFeliceCoeffs seed{true};
    const corr::FlowState a{0.4, 3e-5, d2, rhoW, muW};    // Re = 0.06
    const corr::FlowState b{0.4, 6e-5, d2, rhoW, muW};    // Re = 0.12
    EXPECT_LT(corr::diFelice(b, seed).force, corr::diFelice(a, seed).force);
    // the correct law increases there
    EXPECT_GT(corr::diFelice(b).force, corr::diFelice(a).force);
}

TEST(DiFelice, zeroSlip_finiteKAndSeedConvention)
{
    // Correct law: K(w -> 0) = pi/8 mu d 4.8^2 eps^(1-3.7) (chi -> 3.7 as Re -> 0)
    const corr::FlowState s0 = withSlip(P1, 0.0);
    EXPECT_NEAR(corr::diFelice(s0).K, corr::pi/8.0*muW*d2*4.8*4.8*std::pow(0.8, -2.7), 1e-12*1e-4);
    EXPECT_EQ(corr::diFelice(s0).force, 0.0);
    // Seed evaluation: no zero-slip limit; by documented convention K = 0, F = 0
    const corr::DragResult r = corr::diFelice(s0, corr::DiFeliceCoeffs{true});
    EXPECT_EQ(r.K, 0.0);
    EXPECT_EQ(r.force, 0.0);
}


// * * * * * * * * * * * * * * * powerLaw / proposed2D * * * * * * * * * * * * //

TEST(PowerLaw, proposed2D_matchesHandCalculation_P1P2P3)
{
    // F_d = 1/2 rho w^2 d Cd, Cd = 28.2087 eps^-7.25 Re^-1, Re = rho w d/mu:
    // seed paper (Zhang et al., 2D LBM-DEM), Eqs. 22-23 [force per unit depth, N/m]
    EXPECT_NEAR(corr::powerLaw(P1, corr::proposed2DCoeffs).K, 7.111327352289e-02, relTol*7.1e-02);
    EXPECT_NEAR(corr::powerLaw(P2, corr::proposed2DCoeffs).K, 2.146943151679e+00, relTol*2.1);
    EXPECT_NEAR(corr::powerLaw(P3, corr::proposed2DCoeffs).K, 3.027574809005e-02, relTol*3.0e-02);
    EXPECT_EQ(corr::powerLaw(P1, corr::proposed2DCoeffs).geometry, corr::Geometry::disk);
}

TEST(PowerLaw, genericCoefficients_matchHandCalculation)
{
    // a = 2, b = -3, c = -0.5 at P1: 1/2 rho w^2 d a eps^b Re^c / w (hand, Eq. 22 form)
    EXPECT_NEAR(corr::powerLaw(P1, corr::PowerLawCoeffs{2.0, -3.0, -0.5}).K, 3.4938562148434213e-03, relTol*3.5e-03);
}

TEST(PowerLaw, darcyLike_forceIndependentOfDiameter_cMinus1)
{
    // c = -1: F = a eps^b mu w/2, no d (Darcy-like); exact up to rounding (1e-12)
    const corr::PowerLawCoeffs c = corr::proposed2DCoeffs;
    const double expected = 0.5*28.2087*std::pow(0.8, -7.25)*muW;
    for (double d : {0.5e-3, 1e-3, 2e-3, 4e-3, 1e-2})
    {
        corr::FlowState s = P1;
        s.d = d;
        EXPECT_NEAR(corr::powerLaw(s, c).K, expected, 1e-12*expected) << "d=" << d;
    }
}

TEST(PowerLaw, effectiveCdIsTheFittedCd)
{
    // Cd_eff = |F|/(1/2 rho w^2 d) per unit depth = a eps^b Re^c (Eq. 22 inverted)
    const corr::DragResult r = corr::powerLaw(P1, corr::proposed2DCoeffs);
    const double cd = 28.2087*std::pow(0.8, -7.25)/3.2;
    EXPECT_NEAR(corr::effectiveCd(r, P1), cd, 1e-12*cd);
    EXPECT_NEAR(r.Cd, cd, 1e-12*cd);
}


// * * * * * * * * * * * * * * * * All laws  * * * * * * * * * * * * * * * * //

TEST(AllLaws, forceIncreasesWithSlip_atModerateAndDilutePorosity)
{
    // F = K w strictly increasing in w for every law at eps = 0.5, 0.8, 0.95
    // (the seed's Di Felice evaluation fails this below eps ~ 0.45, see
    // DiFelice.seedPaperEvaluation_forceDecreasesWithSlip_atDenseLowRe)
    for (const NamedLaw& law : allLaws())
    {
        for (double eps : {0.5, 0.8, 0.95})
        {
            double prev = -1.0;
            for (double w = 1e-6; w < 3.0; w *= 1.5)
            {
                const double F = law.f({eps, w, d2, rhoW, muW}).force;
                EXPECT_GT(F, prev) << law.name << " eps=" << eps << " w=" << w;
                prev = F;
            }
        }
    }
}

TEST(AllLaws, forceIncreasesAsPorosityDecreases_exceptSchillerNaumann)
{
    // Hindered-settling laws: denser bed, more drag at the same interstitial
    // slip.  Checked for Re_s <= 100 (KochHill's fitted range; above Re_s ~ 1000
    // its rational F0(phi) lets K dip near eps = 0.8, outside its validity).
    // Gidaspow's jump at 0.8 is upward in the dense direction (Ergun > WenYu).
    for (const NamedLaw& law : allLaws())
    {
        if (!law.porosityDependent)
        {
            continue;
        }
        for (double w : {1e-4, 1.6e-3, 0.05})
        {
            double prev = -1.0;
            for (double eps = 0.99; eps > 0.36; eps -= 0.01)
            {
                const double F = law.f({eps, w, d2, rhoW, muW}).force;
                EXPECT_GT(F, prev) << law.name << " eps=" << eps << " w=" << w;
                prev = F;
            }
        }
    }
}

TEST(AllLaws, forceIsOdd_FofMinusUIsMinusFofU)
{
    // F_vec = K(|u_f - u_p|) (u_f - u_p): swapping fluid and particle velocities,
    // or reversing both, flips the force; K depends on |slip| only (exact)
    for (const NamedLaw& law : allLaws())
    {
        const double uf[2] = {0.03, -0.01}, up[2] = {-0.002, 0.004};
        auto forceVec = [&](const double* a, const double* b, double* F)
        {
            const double dx = a[0] - b[0], dy = a[1] - b[1];
            const double K = law.f({0.7, std::hypot(dx, dy), d2, rhoW, muW}).K;
            F[0] = K*dx;
            F[1] = K*dy;
        };
        double F1[2], F2[2];
        forceVec(uf, up, F1);
        forceVec(up, uf, F2);
        EXPECT_EQ(F1[0], -F2[0]) << law.name;
        EXPECT_EQ(F1[1], -F2[1]) << law.name;
        EXPECT_GT(F1[0], 0.0) << law.name;     // drag pulls the particle along u_f - u_p
        EXPECT_LT(F1[1], 0.0) << law.name;
        // and the magnitude is the law's |F| = K |slip|
        const corr::DragResult r = law.f({0.7, std::hypot(uf[0]-up[0], uf[1]-up[1]), d2, rhoW, muW});
        EXPECT_NEAR(std::hypot(F1[0], F1[1]), r.force, 1e-14*r.force) << law.name;
    }
}

TEST(AllLaws, zeroSlip_zeroForceAndFiniteK)
{
    for (const NamedLaw& law : allLaws())
    {
        for (double eps : {0.4, 0.8, 1.0})
        {
            const corr::DragResult r = law.f({eps, 0.0, d2, rhoW, muW});
            EXPECT_TRUE(std::isfinite(r.K)) << law.name << " eps=" << eps;
            EXPECT_GE(r.K, 0.0) << law.name;
            EXPECT_EQ(r.force, 0.0) << law.name;
            // seed: K = 0 by convention; Ergun at eps = 1 has no viscous term,
            // K = 1.75 rho w V_p/d -> 0 (correct, not a defect)
            if (law.name != "DiFeliceSeed" && !(law.name == "Ergun" && eps == 1.0))
            {
                EXPECT_GT(r.K, 0.0) << law.name << " eps=" << eps;
            }
        }
    }
}

TEST(AllLaws, zeroSlipK_equalsLowSlipLimit)
{
    // K(0) is the limit of K(w) as w -> 0 (not an arbitrary value): within 1e-6
    // relative at w = 1e-16 m/s (Re = 2e-13; largest term DiFelice's
    // 2*0.63 sqrt(Re_s)/4.8 ~ 1e-7)
    for (const NamedLaw& law : allLaws())
    {
        if (law.name == "DiFeliceSeed") continue;
        const double k0 = law.f({0.8, 0.0, d2, rhoW, muW}).K;
        const double k1 = law.f({0.8, 1e-16, d2, rhoW, muW}).K;
        EXPECT_NEAR(k0, k1, 1e-6*k1) << law.name;
    }
}


// * * * * * * * * * * * * * * * * Conversions * * * * * * * * * * * * * * * //

TEST(Conversions, superficialInterstitial_roundTripAndValues)
{
    EXPECT_DOUBLE_EQ(corr::interstitialToSuperficial(2.0e-3, 0.8), 1.6e-3);
    EXPECT_DOUBLE_EQ(corr::superficialToInterstitial(1.6e-3, 0.8), 2.0e-3);
    EXPECT_NEAR(corr::superficialToInterstitial(corr::interstitialToSuperficial(0.37, 0.53), 0.53), 0.37, 1e-15);
    EXPECT_NEAR(corr::ReSuperficial(P1), 0.8*corr::ReInterstitial(P1), 1e-12);
}

TEST(Conversions, hoomansPorosity3D_valuesAndLimits)
{
    // eps3D = 1 - (2/sqrt(pi sqrt 3)) (1 - eps2D)^(3/2): Hoomans, Kuipers, Briels,
    // van Swaaij (1996) Chem. Eng. Sci. 51:99-118 (hand values by refvalues.py)
    EXPECT_DOUBLE_EQ(corr::hoomansPorosity3D(1.0), 1.0);
    EXPECT_NEAR(corr::hoomansPorosity3D(0.8), 0.923313354806, 1e-11);
    EXPECT_NEAR(corr::hoomansPorosity3D(0.5), 0.696869418836, 1e-11);
    // the construction maps 2D hexagonal packing (solid fraction pi/(2 sqrt 3))
    // onto 3D close packing (solid fraction pi/(3 sqrt 2)) exactly
    EXPECT_NEAR(corr::hoomansPorosity3D(1.0 - corr::pi/(2.0*std::sqrt(3.0))),
                1.0 - corr::pi/(3.0*std::sqrt(2.0)), 1e-14);
    EXPECT_DOUBLE_EQ(corr::porosityFor3DLaw(0.8, corr::PorosityMapping::none), 0.8);
    EXPECT_DOUBLE_EQ(corr::porosityFor3DLaw(0.8, corr::PorosityMapping::Hoomans), corr::hoomansPorosity3D(0.8));
}

TEST(Conversions, solidFractionRatio_consistentWithMapping)
{
    for (double e : {0.3, 0.5, 0.8, 0.99})
    {
        EXPECT_NEAR(corr::solidFractionRatio(e, corr::PorosityMapping::Hoomans),
                    (1.0 - corr::hoomansPorosity3D(e))/(1.0 - e), 1e-12) << e;
        EXPECT_DOUBLE_EQ(corr::solidFractionRatio(e, corr::PorosityMapping::none), 1.0);
    }
    EXPECT_DOUBLE_EQ(corr::solidFractionRatio(1.0, corr::PorosityMapping::Hoomans), 0.0);
}

TEST(Conversions, sphereToDisk_threeDiskForceOptions)
{
    const corr::DragResult sph = corr::ergun(P4);
    using corr::DiskForce;
    using corr::PorosityMapping;
    // perSolidVolume: K_disk = K A_disk/V_sphere = 3K/(2d)
    const corr::DragResult a = corr::sphereToDisk(sph, P4, PorosityMapping::none, DiskForce::perSolidVolume);
    EXPECT_NEAR(a.K, 1.5*sph.K/P4.d, 1e-14*a.K);
    EXPECT_EQ(a.geometry, corr::Geometry::disk);
    EXPECT_NEAR(a.force, a.K*P4.slip, 1e-14*a.force);
    // perMixtureVolume without mapping equals perSolidVolume
    const corr::DragResult b = corr::sphereToDisk(sph, P4, PorosityMapping::none, DiskForce::perMixtureVolume);
    EXPECT_NEAR(b.K, a.K, 1e-14*a.K);
    // with Hoomans: times (1 - eps3D)/(1 - eps2D)
    const corr::DragResult c = corr::sphereToDisk(sph, P4, PorosityMapping::Hoomans, DiskForce::perMixtureVolume);
    EXPECT_NEAR(c.K, a.K*(1.0 - corr::hoomansPorosity3D(0.75))/0.25, 1e-12*a.K);
    // perSolidVolume ignores the mapping
    EXPECT_NEAR(corr::sphereToDisk(sph, P4, PorosityMapping::Hoomans, DiskForce::perSolidVolume).K, a.K, 1e-14*a.K);
    // sphereAsDisk leaves K (naive seed-paper use)
    const corr::DragResult e = corr::sphereToDisk(sph, P4, PorosityMapping::none, DiskForce::sphereAsDisk);
    EXPECT_EQ(e.K, sph.K);
    EXPECT_EQ(e.geometry, corr::Geometry::disk);
    // a disk result cannot be converted again
    EXPECT_THROW(corr::sphereToDisk(a, P4, PorosityMapping::none, DiskForce::perSolidVolume), std::logic_error);
}

TEST(Conversions, effectiveCd_sphereUsesFrontalArea)
{
    // Cd_eff = |F|/(1/2 rho w^2 pi d^2/4) for spheres: for Ergun at P4 from the hand F
    // 2.513274122872e-06 N: Cd = F/(0.5*1000*0.02^2*pi*(2e-3)^2/4)
    const double F = 2.513274122872e-06;
    const double expected = F/(0.5*1000.0*0.02*0.02*corr::pi*4e-6/4.0);
    EXPECT_NEAR(corr::effectiveCd(corr::ergun(P4), P4), expected, relTol*expected);
}


/*---------------------------------------------------------------------------*\
    Output of tests/reference/dragReferenceValues.py (python3), pasted above:
# P1: eps=0.8 w=0.0016 d=0.002 rho=1000.0 mu=0.001
  SchillerNaumann  K = 2.513636710770e-05    WenYu     K = 4.379202386740e-05
  Ergun            K = 4.513421445657e-05    Gidaspow  K = 4.379202386740e-05
  HuilinGidaspow   K = 4.446311916199e-05    KochHill  K = 6.571224283359e-05
  Beetstra         K = 6.624397879242e-05    DiFelice  K = 4.467762293355e-05
  DiFeliceSeed     K = 1.906571341768e-05    proposed2D K = 7.111327352289e-02
# P2: eps=0.5 w=0.05
  SchillerNaumann  K = 8.574435938698e-05    WenYu     K = 3.791165040287e-04
  Ergun            K = 3.403392041389e-04    HuilinGidaspow K = 3.404959347361e-04
  KochHill         K = 2.963739239488e-04    Beetstra  K = 3.405975018446e-04
  DiFelice         K = 2.810399062120e-04    DiFeliceSeed K = 1.576349568456e-04
  proposed2D       K = 2.146943151679e+00
# P3: eps=0.9 w=1.0
  SchillerNaumann  K = 6.911503837898e-04    WenYu     K = 8.223797596168e-04
  DiFelice         K = 1.022521402176e-03    DiFeliceSeed K = 8.237088906117e-04
  proposed2D       K = 3.027574809005e-02
# P4: eps=0.75 w=0.02
  WenYu K = 1.030999379072e-04  Ergun K = 1.256637061436e-04
  HuilinGidaspow K = 1.251175407311e-04  KochHill K = 1.087686242099e-04
  Beetstra K = 1.260464667216e-04
\*---------------------------------------------------------------------------*/
