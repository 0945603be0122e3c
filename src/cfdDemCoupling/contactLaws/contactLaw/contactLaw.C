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

#include "contactLaw.H"
#include "inputChecks.H"

namespace Foam
{
    defineTypeNameAndDebug(contactLaw, 0);
    defineRunTimeSelectionTable(contactLaw, dictionary);
}

const Foam::dictionary& Foam::contactLaw::checked
(
    const dictionary& dict,
    const word& type,
    const wordList& coeffNames
)
{
    const word coeffsName(type + "Coeffs");
    for (const entry& e : dict)
    {
        if (coeffNames.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "entry " << e.keyword() << " in "
                << inputChecks::where(dict).c_str() << ": a coefficient of "
                << type << ", it belongs in " << coeffsName << " (the former"
                << " layout put it beside type, where it is not read); move"
                << " it into " << coeffsName << " { " << e.keyword()
                << " ...; }" << exit(FatalIOError);
        }
    }

    // The other laws' <type>Coeffs are kept for switching type
    wordList valid{"type", "restitution", "friction", "rollingFriction"};
    for (const word& name : dictionaryConstructorTablePtr_->sortedToc())
    {
        valid.append(name + "Coeffs");
    }
    inputChecks::checkEntries(dict, valid);
    inputChecks::checkEntries(dict.subOrEmptyDict(coeffsName), coeffNames);
    return dict;
}


Foam::contactLaw::contactLaw
(
    const dictionary& dict,
    const word& type,
    const wordList& coeffNames
)
:
    dict_(checked(dict, type, coeffNames)),
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    restitution_
    (
        inputChecks::getChecked(dict, "restitution", inputChecks::unitOpenLow)
    ),
    friction_
    (
        inputChecks::getCheckedOrDefault
        (
            dict, "friction", 0, inputChecks::nonNegative
        )
    ),
    rollingFriction_
    (
        inputChecks::getCheckedOrDefault
        (
            dict, "rollingFriction", 0, inputChecks::nonNegative
        )
    ),
    law_()
{}

// ************************************************************************* //
