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
    Foam::dragModels::DiFelice

Description
    Di Felice drag with its Reynolds-dependent voidage function.
    \f[ F = \frac{1}{8} C_D \rho \pi d^2 \alpha_f^{2-\chi} w^2, \quad
        C_D = \left(0.63 + \frac{4.8}{\sqrt{Re}}\right)^2, \quad
        Re = \frac{\alpha_f \rho w d}{\mu} \f]
    \f[ \chi = 3.7 - 0.65 \exp\left(-\frac{(1.5 - \log_{10} Re)^2}{2}\right)
    \f]
    (1/2 rho U^2 pi d^2/4 C_D alphaF^-chi on the superficial U = alphaF w).

    seedPaperEvaluation (default false) reproduces the evaluation printed in
    the seed paper's Table 1 (2D DEM-LBM-IMB study, validation/seedTable1/README.md): the
    square root is missing, C_D = (0.63 + 4.8/Re)^2, with Re = rho w d/mu on
    the interstitial w and F = 1/8 C_D rho pi d^2 alphaF^(1-chi) w^2.  Use it
    only to reproduce the paper; it has no zero-slip limit (F(0) = 0 is
    returned by convention).
    (3D law: force on one sphere; see dragModel for the use of 3D laws on disks.)

    Validity: 1e-2 < Re < 1e4, fitted on 0.4 < alphaF < 1.

    Reference:
    \verbatim
    Di Felice, R. (1994). The voidage function for fluid-particle
    interaction systems. Int. J. Multiphase Flow 20(1):153-159.
    \endverbatim

Usage
    \verbatim
    drag
    {
        type            DiFelice;
        DiFeliceCoeffs
        {
            seedPaperEvaluation false;
        }
    }
    \endverbatim

    Where the entries of DiFeliceCoeffs are:
    \table
        Property        | Description                              | Required | Default
        seedPaperEvaluation | reproduce the seed paper's Table 1 evaluation | no       | false
    \endtable

See also
    Foam::dragModel, src/correlations/dragCorrelations.hpp

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef DiFelice_H
#define DiFelice_H

#include "dragModel.H"
#include "dragCorrelations.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class DiFelice Declaration
\*---------------------------------------------------------------------------*/

class DiFelice
:
    public dragModel
{
    // Private Data

        //- Coefficients, read once at construction
        const corr::DiFeliceCoeffs c_;


protected:

    // Protected Member Functions

        //- The law's own result
        corr::DragResult evaluateNative
        (
            const corr::FlowState& s
        ) const override;


public:

    //- Runtime type information
    TypeName("DiFelice");


    // Constructors

        //- Construct from the drag dictionary
        explicit DiFelice(const dictionary& dict);


    //- Destructor
    virtual ~DiFelice() = default;


    // Member Functions

        //- Geometry of the law: sphere (3D)
        corr::Geometry lawGeometry() const override
        {
            return corr::Geometry::sphere;
        }

        //- The coefficients used
        dictionary coeffsUsed() const override
        {
            dictionary d;
            d.add("seedPaperEvaluation", c_.seedPaperEvaluation);
            return d;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
