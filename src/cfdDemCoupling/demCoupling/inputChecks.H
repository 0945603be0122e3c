/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::inputChecks

Description
    The checks of constant/couplingProperties shared by the coupling and
    its run-time families (contact laws): every entry of a dictionary must
    be one its reader uses, and every number read must be finite and in
    its range.  Each failure is a FatalIOError on the dictionary naming
    the file, the dictionary (e.g. particles.generator), the key, the
    value or the closest valid name (io::closestName, src/io/caseSchema)
    and the valid list or range.

SourceFiles
    inputChecks.C

\*---------------------------------------------------------------------------*/

#ifndef inputChecks_H
#define inputChecks_H

#include "dictionary.H"
#include "wordList.H"

#include <limits>
#include <string>

namespace Foam
{
namespace inputChecks
{

//- The file of dict and its place in it: "dictionary particles of <file>",
//  or "<file> (top level)"
string where(const dictionary& dict);

//- FatalIOError for the first entry of dict not in valid (FoamFile, the
//  header OpenFOAM adds, is always allowed); note, when not empty, is
//  appended to the message (e.g. where a misplaced key belongs)
void checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    const string& note = ""
);

//- An interval of the real line; hi = inf for no upper bound
struct interval
{
    scalar lo;
    bool loOpen;
    scalar hi;
    bool hiOpen;

    bool contains(const scalar v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
};

constexpr scalar inf = std::numeric_limits<scalar>::infinity();

//- (0, inf), [0, inf), (0, 1), (0, 1]
constexpr interval positive{0, true, inf, true};
constexpr interval nonNegative{0, false, inf, true};
constexpr interval openUnit{0, true, 1, true};
constexpr interval unitOpenLow{0, true, 1, false};

//- The shortest text that reads back as v ("0.3", "inf", "-1e-05")
std::string format(const scalar v);

//- "(0, 1]"
string describe(const interval& r);

//- FatalIOError on dict unless value is finite and in r
void checkRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const interval& r
);

//- A required scalar entry, checked with checkRange
scalar getChecked(const dictionary& dict, const word& key, const interval& r);

//- An optional scalar entry, checked with checkRange when present
scalar getCheckedOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const interval& r
);

} // End namespace inputChecks
} // End namespace Foam

#endif

// ************************************************************************* //
