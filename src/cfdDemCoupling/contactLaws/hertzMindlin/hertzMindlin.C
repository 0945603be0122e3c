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

#include "hertzMindlin.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace contactLaws
{
    defineTypeNameAndDebug(hertzMindlin, 0);
    addToRunTimeSelectionTable(contactLaw, hertzMindlin, dictionary);
}
}

Foam::contactLaws::hertzMindlin::hertzMindlin
(
    const dictionary& dict,
    const dem::ParticleSet&
)
:
    contactLaw(dict, typeName)
{
    construct([&]
    {
        const scalar E = coeffs_.get<scalar>("youngModulus");
        const scalar nu = coeffs_.get<scalar>("poissonRatio");
        return dem::ContactLaw::hertzMindlinFromMaterials
        (
            E, nu, E, nu, restitution_, friction_
        );
    });
}

// ************************************************************************* //
