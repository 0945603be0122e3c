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
    Foam::contactLaws::hertzMindlin

Description
    2D Hertz line contact (parallel cylinders of the mesh depth) with
    Mindlin's tangential stiffness (dem::ContactLaw, hertzMindlin), from
    one material's Young's modulus and Poisson ratio.

Usage
    \verbatim
    contact
    {
        type            hertzMindlin;
        restitution     0.5;
        friction        0.3;
        hertzMindlinCoeffs
        {
            youngModulus    1e7;    // [Pa]
            poissonRatio    0.3;
        }
    }
    \endverbatim

    Reference:
    \verbatim
    Johnson K.L. (1985) Contact Mechanics, Cambridge University Press, ch. 4.
    Mindlin R.D. (1949) J. Appl. Mech. 16, 259-268.
    \endverbatim

SourceFiles
    hertzMindlin.C

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_hertzMindlin_H
#define contactLaws_hertzMindlin_H

#include "contactLaw.H"

namespace Foam
{
namespace contactLaws
{

class hertzMindlin
:
    public contactLaw
{
public:

    TypeName("hertzMindlin");

    hertzMindlin(const dictionary& dict, const dem::ParticleSet& particles);

    virtual ~hertzMindlin() = default;
};

} // End namespace contactLaws
} // End namespace Foam

#endif

// ************************************************************************* //
