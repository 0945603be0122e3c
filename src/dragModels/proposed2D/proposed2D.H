/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: 2D CFD-DEM drag library
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::dragModels::proposed2D

Description
    The seed paper's 2D drag law for disks, force per unit depth.
    \f[ F = \frac{1}{2} \rho w^2 d C_D, \quad
        C_D = a \, \alpha_f^{b} Re^{c}, \quad Re = \frac{\rho w d}{\mu} \f]
    with a = 28.2087, b = -7.25, c = -1 (Eq. 22-23) and the interstitial w.
    With c = -1 the force, F = a alphaF^b mu w/2, does not depend on d.
    (2D law: force per unit depth on one disk; see dragModel for the use of 3D laws on disks.)

    Validity: 2D disk packings, 0.53 <= alphaF <= 0.90, Re < ~10 (the data fitted).

    Reference:
    \verbatim
    The seed paper (validation/seedTable1/README.md): Revisiting the empirical particle-fluid
    coupling model used in DEM-CFD by high-resolution DEM-LBM-IMB
    simulations: a 2D perspective. Eq. 22-23.
    \endverbatim

Usage
    \verbatim
    drag
    {
        type            proposed2D;
        proposed2DCoeffs
        {
            a               28.2087;
            b               -7.25;
            c               -1;
        }
    }
    \endverbatim

    Where the entries of proposed2DCoeffs are:
    \table
        Property        | Description                              | Required | Default
        a               | prefactor                                | no       | 28.2087
        b               | porosity exponent                        | no       | -7.25
        c               | Reynolds exponent                        | no       | -1
    \endtable

See also
    Foam::dragModels::powerLaw (the same form, coefficients required),
    src/correlations/dragCorrelations.hpp

SourceFiles
    proposed2D.C

\*---------------------------------------------------------------------------*/

#ifndef proposed2D_H
#define proposed2D_H

// By path: finiteVolume has a powerLaw.H of its own (a porosity model)
#include "../powerLaw/powerLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                         Class proposed2D Declaration
\*---------------------------------------------------------------------------*/

class proposed2D
:
    public powerLaw
{
public:

    //- Runtime type information
    TypeName("proposed2D");


    // Constructors

        //- Construct from the drag dictionary; coefficients default to the
        //  seed paper's Eq. 23
        explicit proposed2D(const dictionary& dict);


    //- Destructor
    virtual ~proposed2D() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
