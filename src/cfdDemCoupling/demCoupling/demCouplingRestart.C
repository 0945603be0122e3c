/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cfdDem2D: unresolved 2D CFD-DEM coupling
   \\    /   O peration     |
    \\  /    A nd           | Built against OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Restart: the DEM state of every write time, <case>/<time>/dem
    (dem/io/StateFile: motion, last forces, contact history, neighbour list,
    wall contacts, time, plus the coupling's steady measure), written after
    every rank's fields with its state.csv last; a time folder with fields
    but no dem/state.csv is an interrupted write and is refused.

\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "OSspecific.H"
#include "IOdictionary.H"

#include "io/StateFile.hpp"

#include <map>
#include <string>

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::demCoupling::stateDir(const Time& runTime)
{
    return
        runTime.rootPath()/runTime.globalCaseName()/runTime.timeName()/"dem";
}


bool Foam::demCoupling::hasState(const Time& runTime)
{
    return isFile(stateDir(runTime)/dem::stateMarkerFile());
}


void Foam::demCoupling::checkStartTime(Time& runTime)
{
    if
    (
        runTime.writeFormat() == IOstream::ASCII
     && IOstream::defaultPrecision() < 17
    )
    {
        Info<< "Note: writeFormat ascii, writePrecision "
            << IOstream::defaultPrecision() << ": a restart from these time"
            << " folders continues from fields rounded to that many digits;"
            << " writeFormat binary (or writePrecision 17) makes it exact"
            << nl << endl;
    }

    const fileName timeDict = runTime.timePath()/"uniform"/"time";
    if (!hasState(runTime))
    {
        // OpenFOAM writes uniform/time first at a write time, the DEM state
        // comes last: fields without a state are an interrupted write
        if (isFile(timeDict) || isDir(stateDir(runTime)))
        {
            FatalErrorInFunction
                << "time folder " << runTime.timePath() << " is incomplete:"
                << " it has fields but no DEM state "
                << stateDir(runTime)/dem::stateMarkerFile()
                << " (written last at every write time), so its write was"
                << " interrupted, or it was written by another solver."
                << nl << "    Remove that time folder to restart from the"
                << " previous write time, or set startFrom/startTime in"
                << " system/controlDict to a complete one."
                << exit(FatalError);
        }
        return;
    }

    // The time folder's name is rounded to timePrecision; the exact value
    // makes time-dependent boundary conditions continue bitwise
    if (isFile(timeDict))
    {
        IOdictionary dict
        (
            IOobject
            (
                "time", runTime.timeName(), "uniform", runTime,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        scalar value = runTime.value();
        if (dict.readIfPresent("value", value))
        {
            runTime.setTime(value, runTime.timeIndex());
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::readStateParticles(const scalar rhoS)
{
    const fileName dir = stateDir(mesh_.time());
    std::map<std::string, double> entries;
    try
    {
        restartState_.reset
        (
            new dem::SimulationState(dem::readState(dir, &entries))
        );
        const dem::SimulationState& s = *restartState_;
        for (std::size_t i = 0; i < s.x.size(); ++i)
        {
            // 2r then r = d/2 is exact: the radius is the one written
            sim_.particles.add
            (
                s.x[i], 2*s.radius[i], rhoS, 0, s.v[i], s.omega[i]
            );
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "restart from time " << mesh_.time().timeName() << ": "
            << e.what() << exit(FatalError);
    }
    const dem::SimulationState& s = *restartState_;
    lastForce_ = entries.count("lastForce") ? entries["lastForce"] : -1;
    lastFlux_ = entries.count("lastFlux") ? entries["lastFlux"] : -1;
    change_ = entries.count("change") ? entries["change"] : GREAT;
    Info<< "Restart: " << s.x.size() << " particles, " << s.pairs.size()
        << " neighbour pairs and " << s.wallContacts.size()
        << " wall contacts at DEM step " << s.steps << " from " << dir
        << endl;
}


void Foam::demCoupling::restoreState()
{
    try
    {
        sim_.restore(*restartState_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "restart from " << stateDir(mesh_.time()) << ": " << e.what()
            << " (the mesh's walls changed since it was written?)"
            << exit(FatalError);
    }
    restartState_.reset();
}


void Foam::demCoupling::discardState() const
{
    if (Pstream::master())
    {
        rm(stateDir(mesh_.time())/dem::stateMarkerFile());
    }
}


void Foam::demCoupling::writeState() const
{
    const fileName dir = stateDir(mesh_.time());
    try
    {
        dem::writeState
        (
            dir, sim_.state(),
            {{"lastForce", lastForce_}, {"lastFlux", lastFlux_},
             {"change", change_}}
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "cannot write the DEM state " << dir << ": " << e.what()
            << exit(FatalError);
    }
}


// ************************************************************************* //
