/*---------------------------------------------------------------------------*\
    listCommand.cpp -- dragCalc list: every law, its geometry, summary and
    coefficients with their defaults
\*---------------------------------------------------------------------------*/

#include "commands.hpp"

#include <cstdio>

namespace dragCalc
{

int runList()
{
    std::printf("%-16s %-8s %s\n", "name", "geometry", "summary / coefficients (default)");
    for (const auto& spec : corr::dragLawSpecs())
    {
        std::printf("%-16s %-8s %s\n", spec.name.c_str(), corr::name(spec.geometry),
                    spec.summary.c_str());
        if (spec.coeffs.empty())
        {
            std::printf("%26s(no coefficients)\n", "");
        }
        for (const auto& c : spec.coeffs)
        {
            const std::string def = c.defaultValue.empty() ? "required" : c.defaultValue;
            std::printf("%26s%-20s %-9s %s\n", "", c.name.c_str(), def.c_str(),
                        c.description.c_str());
        }
    }
    std::printf
    (
        "\nsphere: K [N s/m], force [N] on one sphere; disk: K [N s/m2], force [N/m]"
        " per unit depth on one disk.\nw = |u_f - u_p| is the interstitial slip, eps the"
        " porosity, eps w the superficial slip.\nSet coefficients with -c key=value.\n"
    );
    return exitOk;
}

} // namespace dragCalc
