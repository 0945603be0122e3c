/*---------------------------------------------------------------------------*\
    lawOptions.cpp -- dragCalc: the drag-law options (see lawOptions.hpp)
\*---------------------------------------------------------------------------*/

#include "lawOptions.hpp"

#include "cliInput.hpp"

namespace dragCalc
{

void addLawOptions(CLI::App* app, LawOptions& o)
{
    app->add_option("-m,--model", o.model, "drag law (see 'dragCalc list')")->required();
    app->add_option
    (
        "-c,--coeff", o.coeffs,
        "coefficient key=value of the law (repeatable), e.g. -c n=2.65"
    );
    app->add_option
    (
        "--dimension", o.dimension,
        "native: the law's own geometry (sphere or disk); 2D: force per unit depth "
        "on a disk (corr::evaluateOnDisk)"
    )->check(CLI::IsMember({"native", "2D"}))->capture_default_str();
    o.porosityMappingOpt = app->add_option
    (
        "--porosity-mapping", o.porosityMapping,
        "3D law in 2D: porosity the law sees (needs --dimension 2D)"
    )->check(CLI::IsMember({"none", "Hoomans"}))->capture_default_str();
    o.diskForceOpt = app->add_option
    (
        "--disk-force", o.diskForce,
        "3D law in 2D: sphere -> disk force conversion (needs --dimension 2D)"
    )->check(CLI::IsMember({"perSolidVolume", "perMixtureVolume", "sphereAsDisk"}))
     ->capture_default_str();
}

corr::DragLaw buildLaw(const LawOptions& o)
{
    corr::CoeffValues given;
    for (const auto& kv : o.coeffs)
    {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
        {
            throw UsageError("-c '" + kv + "': expected key=value");
        }
        const std::string key = kv.substr(0, eq);
        if (given.count(key))
        {
            throw UsageError("-c: coefficient '" + key + "' given twice");
        }
        given[key] = kv.substr(eq + 1);
    }
    try
    {
        return corr::makeDragLaw(o.model, given);
    }
    catch (const std::invalid_argument& e)
    {
        throw UsageError(e.what());
    }
}

EvalOptions evalOptions(const LawOptions& o)
{
    EvalOptions e;
    e.dimension = o.dimension == "2D" ? Dimension::twoD : Dimension::native;
    if (e.dimension == Dimension::native)
    {
        for (const CLI::Option* opt : {o.porosityMappingOpt, o.diskForceOpt})
        {
            if (opt->count() > 0)
            {
                throw UsageError(opt->get_name() + " only applies with --dimension 2D");
            }
        }
    }
    e.disk.porosityMapping = corr::porosityMappingFromName(o.porosityMapping);
    e.disk.diskForce = corr::diskForceFromName(o.diskForce);
    return e;
}

std::string evaluationText(const corr::DragLaw& law, const EvalOptions& e)
{
    std::string s = std::string(law.geometry() == corr::Geometry::sphere ? "3D" : "2D")
      + " law";
    if (e.dimension == Dimension::native || law.geometry() == corr::Geometry::disk)
    {
        return s + ", native geometry";
    }
    return s + " on a 2D disk: porosity mapping " + corr::name(e.disk.porosityMapping)
      + ", disk force " + corr::name(e.disk.diskForce);
}

} // namespace dragCalc
