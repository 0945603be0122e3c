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

#include "contactLaw.H"

Foam::autoPtr<Foam::contactLaw> Foam::contactLaw::New
(
    const dictionary& dict,
    const dem::ParticleSet& particles
)
{
    // 'model' is not this family's selection keyword: a dictionary using
    // it is refused with the right one, never read with a default law
    if (dict.found("model", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "entry model in " << dict.name() << ": the contact law is"
            << " selected with 'type' (parameters in <type>Coeffs, see"
            << " applications/solvers/cfdDemFoam2D/README.md); replace"
            << " 'model' by 'type', valid types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word lawType(dict.get<word>("type"));

    Info<< "Selecting contact law " << lawType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(lawType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "contactLaw",
            lawType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<contactLaw>(cstrIter()(dict, particles));
}

// ************************************************************************* //
