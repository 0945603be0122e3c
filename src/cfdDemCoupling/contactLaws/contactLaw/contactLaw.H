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
    Foam::contactLaw

Description
    Run-time selectable DEM contact law of the coupled solver (one material):
    each law reads its parameters from the dictionary and constructs the
    framework-free dem::ContactLaw (src/dem/contact/ContactLaw.hpp) that
    the DEM integrates.  The type name is the dem::ContactModel name.

    Entries common to all laws sit in the contact dictionary itself; the
    law's own parameters in its <type>Coeffs sub-dictionary.  The former
    selection keyword 'model' is a FatalIOError naming 'type' and the valid
    names.  Every entry is checked (inputChecks.H): an unknown key of the
    contact dictionary or of the law's <type>Coeffs is a FatalIOError with
    the closest valid name and the valid list; a coefficient of the law
    left in the contact dictionary (the former layout) is refused saying it
    belongs in <type>Coeffs; every number must be finite and in its range.
    The <type>Coeffs of the other laws are allowed (kept for switching
    type) and not read.

Usage
    \verbatim
    contact
    {
        type            linearSpringDashpot;  // | hertzMindlin
        restitution     0.5;        // normal coefficient of restitution, (0, 1]
        friction        0.3;        // Coulomb coefficient, >= 0 (default 0)
        rollingFriction 0;          // rolling resistance mu_r, >= 0 (default 0)
        linearSpringDashpotCoeffs
        {
            collisionTime   2e-4;   // [s], or stiffness [N/m]: one of them
        }
        hertzMindlinCoeffs
        {
            youngModulus    1e7;    // [Pa], > 0
            poissonRatio    0.3;    // (-1, 0.5)
        }
    }
    \endverbatim

    Reference (the laws themselves): src/dem/contact/ContactLaw.hpp.

SourceFiles
    contactLaw.C
    contactLawNew.C
    contactLawTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_H
#define contactLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"

#include "contact/ContactLaw.hpp"
#include "particles/ParticleSet.hpp"

namespace Foam
{

class contactLaw
{
protected:

    //- The contact dictionary
    const dictionary& dict_;

    //- The law's <type>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;

    //- restitution (required), friction and rollingFriction (default 0)
    const scalar restitution_;
    const scalar friction_;
    const scalar rollingFriction_;

    //- The framework-free law built by the derived class
    dem::ContactLaw law_;

    //- The contact dictionary after the checks of its entries and of
    //  those of <type>Coeffs (see Description)
    static const dictionary& checked
    (
        const dictionary& dict,
        const word& type,
        const wordList& coeffNames
    );


public:

    TypeName("contactLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactLaw,
        dictionary,
        (const dictionary& dict, const dem::ParticleSet& particles),
        (dict, particles)
    );

    //- Construct from the contact dictionary, the law's type name and
    //  the names of the coefficients it reads from <type>Coeffs (the
    //  dictionaries are checked before anything is read)
    contactLaw
    (
        const dictionary& dict,
        const word& type,
        const wordList& coeffNames
    );

    contactLaw(const contactLaw&) = delete;
    void operator=(const contactLaw&) = delete;

    //- Select by 'type' from the contact dictionary
    static autoPtr<contactLaw> New
    (
        const dictionary& dict,
        const dem::ParticleSet& particles
    );

    virtual ~contactLaw() = default;

    //- The framework-free law, rolling friction included
    const dem::ContactLaw& law() const { return law_; }

    //- Build law_ with make() (a dem::InputError becomes a FatalIOError
    //  on the law's dictionary) and set the rolling friction
    template<class Make>
    void construct(const Make& make);
};

} // End namespace Foam

#include "contactLawTemplates.C"

#endif

// ************************************************************************* //
