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

#include "linearSpringDashpot.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace contactLaws
{
    defineTypeNameAndDebug(linearSpringDashpot, 0);
    addToRunTimeSelectionTable(contactLaw, linearSpringDashpot, dictionary);
}
}

Foam::contactLaws::linearSpringDashpot::linearSpringDashpot
(
    const dictionary& dict,
    const dem::ParticleSet& particles
)
:
    contactLaw(dict, typeName)
{
    construct([&]
    {
        if (coeffs_.found("stiffness"))
        {
            return dem::ContactLaw::linearFromStiffness
            (
                coeffs_.get<scalar>("stiffness"), restitution_, friction_
            );
        }
        // all particles fixed: minMass() is infinite, take the first
        const double mMin = particles.minMass() < 1e300
            ? particles.minMass() : particles.mass[0];
        return dem::ContactLaw::linearFromCollisionTime
        (
            coeffs_.get<scalar>("collisionTime"), restitution_, 0.5*mMin,
            friction_
        );
    });
}

// ************************************************************************* //
