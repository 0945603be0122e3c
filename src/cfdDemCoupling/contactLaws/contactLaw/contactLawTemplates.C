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

#include "error.H"

template<class Make>
void Foam::contactLaw::construct(const Make& make)
{
    try
    {
        law_ = make();
        law_.rollingFriction = rollingFriction_;
    }
    catch (const dem::InputError& err)
    {
        FatalIOErrorInFunction(dict_)
            << "contact law " << type() << ": " << err.what()
            << exit(FatalIOError);
    }
}

// ************************************************************************* //
