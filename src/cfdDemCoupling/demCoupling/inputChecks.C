/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

// Framework-free first: nlohmann/json (in caseSchema.hpp) must not see
// OpenFOAM's macros
#include "caseSchema.hpp"

#include "inputChecks.H"
#include "error.H"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::string Foam::inputChecks::where(const dictionary& dict)
{
    // A sub-dictionary's name is its file's name + ".scope"; the file's
    // own name has no '.' (couplingProperties, controlDict)
    const std::string& name = dict.name();
    const auto slash = name.rfind('/');
    const auto dot = name.find('.', slash == std::string::npos ? 0 : slash);
    if (dot == std::string::npos)
    {
        return name + " (top level)";
    }
    return "dictionary " + name.substr(dot + 1) + " of " + name.substr(0, dot);
}


std::string Foam::inputChecks::format(const scalar v)
{
    // Fewest %g digits that read back as v: what the user typed, not 17
    // digits of its binary value
    char buf[32];
    int digits = 1;
    for (; digits < 17; ++digits)
    {
        std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
        if (!std::isfinite(v) || std::strtod(buf, nullptr) == v)
        {
            break;
        }
    }
    // 2500, not 2.5e+03
    const int e = v == 0 || !std::isfinite(v)
        ? 0 : int(std::floor(std::log10(std::abs(v))));
    if (e >= digits && e < 16)
    {
        digits = e + 1;
    }
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    return buf;
}


void Foam::inputChecks::checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    const string& note
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile" || valid.found(key))
        {
            continue;
        }
        const std::vector<std::string> names(valid.begin(), valid.end());
        FatalIOErrorInFunction(dict)
            << "unknown entry '" << key << "' in " << where(dict).c_str()
            << "; did you mean '" << io::closestName(key, names).c_str()
            << "'?" << (note.empty() ? "" : " ") << note.c_str()
            << " Valid entries: " << io::listOf(names).c_str()
            << exit(FatalIOError);
    }
}


Foam::string Foam::inputChecks::describe(const interval& r)
{
    return (r.loOpen ? "(" : "[") + format(r.lo) + ", " + format(r.hi)
        + (r.hiOpen ? ")" : "]");
}


void Foam::inputChecks::checkRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const interval& r
)
{
    if (!std::isfinite(value) || !r.contains(value))
    {
        FatalIOErrorInFunction(dict)
            << "entry " << key << " " << format(value).c_str() << " in "
            << where(dict).c_str() << " must be a finite number in "
            << describe(r).c_str() << exit(FatalIOError);
    }
}


Foam::scalar Foam::inputChecks::getChecked
(
    const dictionary& dict,
    const word& key,
    const interval& r
)
{
    const scalar v = dict.get<scalar>(key);
    checkRange(dict, key, v, r);
    return v;
}


Foam::scalar Foam::inputChecks::getCheckedOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const interval& r
)
{
    const scalar v = dict.getOrDefault<scalar>(key, deflt);
    if (dict.found(key))
    {
        checkRange(dict, key, v, r);
    }
    return v;
}


// ************************************************************************* //
