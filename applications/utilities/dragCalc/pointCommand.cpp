/*---------------------------------------------------------------------------*\
    pointCommand.cpp -- dragCalc point: one flow state -> geometry, Re, Cd,
    CdEff, K and force, as text or as one CSV row
\*---------------------------------------------------------------------------*/

#include "commands.hpp"

#include "cliInput.hpp"

#include <cstdio>

namespace dragCalc
{

int runPoint(const PointOptions& o)
{
    const corr::DragLaw law = buildLaw(o.law);
    const EvalOptions e = evalOptions(o.law);
    const double w =
        o.velocity == "superficial" ? corr::superficialToInterstitial(o.u, o.alphaF) : o.u;
    const corr::FlowState s{o.alphaF, w, o.d, o.rho, o.mu};
    corr::DragResult r;
    try
    {
        r = evaluate(law, s, e);
    }
    catch (const corr::InvalidInput& ex)
    {
        throw InputError(ex.what());
    }

    if (o.format == "csv")
    {
        std::printf
        (
            "alphaF,d,u_interstitial,rho,mu,geometry,Re,Cd,CdEff,K,force\n%s,%s,%s,%s,%s,%s\n",
            formatNumber(o.alphaF).c_str(), formatNumber(o.d).c_str(),
            formatNumber(w).c_str(), formatNumber(o.rho).c_str(),
            formatNumber(o.mu).c_str(), resultCsvCells(r, s).c_str()
        );
        return exitOk;
    }
    std::printf("law       %s (%s)\n", law.name().c_str(), evaluationText(law, e).c_str());
    std::printf
    (
        "input     alphaF %s, d %s m, u %s m/s interstitial (U %s m/s superficial),"
        " rho %s kg/m3, mu %s Pa s\n",
        formatNumber(o.alphaF).c_str(), formatNumber(o.d).c_str(), formatNumber(w).c_str(),
        formatNumber(corr::interstitialToSuperficial(w, o.alphaF)).c_str(),
        formatNumber(o.rho).c_str(), formatNumber(o.mu).c_str()
    );
    std::printf("geometry  %s\n", corr::name(r.geometry));
    std::printf("Re        %s\n", formatNumber(r.Re).c_str());
    std::printf("Cd        %s\n", formatNumber(r.Cd, "none").c_str());
    std::printf("CdEff     %s\n", formatNumber(corr::effectiveCd(r, s), "none").c_str());
    std::printf("K         %s %s\n", formatNumber(r.K).c_str(), KUnit(r.geometry));
    std::printf("force     %s %s\n", formatNumber(r.force).c_str(), forceUnit(r.geometry));
    return exitOk;
}

} // namespace dragCalc
