/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::contactLaws::linearSpringDashpot

Description
    Linear spring-dashpot contact (dem::ContactLaw, linearSpringDashpot):
    normal stiffness given directly, or from a collision time for the
    contact of two of the lightest disks (effective mass m_min/2), the
    dashpot set from the restitution for every pair mass; k_t = k_n/3.

Usage
    \verbatim
    contact
    {
        type            linearSpringDashpot;
        restitution     0.5;
        friction        0.3;
        linearSpringDashpotCoeffs   // exactly one of the two, > 0
        {
            collisionTime   2e-4;   // [s]
            // stiffness    1e4;    // [N/m], instead of collisionTime
        }
    }
    \endverbatim

    Reference: Cundall P.A., Strack O.D.L. (1979) Geotechnique 29, 47-65.

SourceFiles
    linearSpringDashpot.C

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_linearSpringDashpot_H
#define contactLaws_linearSpringDashpot_H

#include "contactLaw.H"

namespace Foam
{
namespace contactLaws
{

class linearSpringDashpot
:
    public contactLaw
{
public:

    TypeName("linearSpringDashpot");

    linearSpringDashpot
    (
        const dictionary& dict,
        const dem::ParticleSet& particles
    );

    virtual ~linearSpringDashpot() = default;
};

} // End namespace contactLaws
} // End namespace Foam

#endif

// ************************************************************************* //
