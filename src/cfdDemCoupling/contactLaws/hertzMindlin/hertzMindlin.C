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
#include "inputChecks.H"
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
    contactLaw(dict, typeName, {"youngModulus", "poissonRatio"})
{
    using namespace inputChecks;
    construct([&]
    {
        const scalar E = getChecked(coeffs_, "youngModulus", positive);
        const scalar nu =
            getChecked(coeffs_, "poissonRatio", interval{-1, true, 0.5, true});
        return dem::ContactLaw::hertzMindlinFromMaterials
        (
            E, nu, E, nu, restitution_, friction_
        );
    });
}

// ************************************************************************* //
