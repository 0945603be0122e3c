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
    names.

Usage
    \verbatim
    contact
    {
        type            linearSpringDashpot;  // | hertzMindlin
        restitution     0.5;        // normal coefficient of restitution
        friction        0.3;        // Coulomb coefficient (default 0)
        rollingFriction 0;          // rolling resistance mu_r (default 0)
        linearSpringDashpotCoeffs
        {
            collisionTime   2e-4;   // [s], or stiffness [N/m]
        }
        hertzMindlinCoeffs
        {
            youngModulus    1e7;    // [Pa]
            poissonRatio    0.3;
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

    //- Construct from the contact dictionary and the law's type name
    contactLaw(const dictionary& dict, const word& type);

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
