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
#include "inputChecks.H"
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
    contactLaw(dict, typeName, {"collisionTime", "stiffness"})
{
    using namespace inputChecks;
    // Exactly one of the two: a second one would be silently ignored
    if (coeffs_.found("stiffness") == coeffs_.found("collisionTime"))
    {
        FatalIOErrorInFunction(coeffs_)
            << "give exactly one of collisionTime [s] and stiffness [N/m] in "
            << where(coeffs_).c_str() << exit(FatalIOError);
    }
    construct([&]
    {
        if (coeffs_.found("stiffness"))
        {
            return dem::ContactLaw::linearFromStiffness
            (
                getChecked(coeffs_, "stiffness", positive), restitution_,
                friction_
            );
        }
        // all particles fixed: minMass() is infinite, take the first
        const double mMin = particles.minMass() < 1e300
            ? particles.minMass() : particles.mass[0];
        return dem::ContactLaw::linearFromCollisionTime
        (
            getChecked(coeffs_, "collisionTime", positive), restitution_,
            0.5*mMin, friction_
        );
    });
}

// ************************************************************************* //
