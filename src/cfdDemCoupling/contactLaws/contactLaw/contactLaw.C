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

namespace Foam
{
    defineTypeNameAndDebug(contactLaw, 0);
    defineRunTimeSelectionTable(contactLaw, dictionary);
}

Foam::contactLaw::contactLaw(const dictionary& dict, const word& type)
:
    dict_(dict),
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    restitution_(dict.get<scalar>("restitution")),
    friction_(dict.getOrDefault<scalar>("friction", 0)),
    rollingFriction_(dict.getOrDefault<scalar>("rollingFriction", 0)),
    law_()
{}

// ************************************************************************* //
