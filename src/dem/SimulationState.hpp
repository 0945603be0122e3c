/*---------------------------------------------------------------------------*\
Class
    dem::SimulationState

Description
    Everything Simulation::step() needs beyond the set-up (the particles'
    radii, densities and materials, the laws, the domain and the walls'
    geometry come from the case): the particles' motion and last forces,
    the neighbour list with its contact history and build positions, the
    wall-contact records, the walls' positions, the time and step count.
    Simulation::state() takes it, Simulation::restore() puts it back after
    setup(); a run restored from it continues as if never interrupted,
    bitwise (tests/dem/TestState.cpp).  io/StateFile writes and reads it.
\*---------------------------------------------------------------------------*/
#pragma once

#include "contact/ContactLaw.hpp"
#include "core/Types.hpp"

#include <vector>

namespace dem
{

struct SimulationState
{
    //- A pair of the neighbour list (i < j), its contact history and its
    //  last force on i, torques on i and j, elastic energy
    struct PairRecord
    {
        int i;
        int j;
        ContactHistory history;
        Vec2 force;
        double torqueI;
        double torqueJ;
        double energy;
    };

    //- A (particle, wall) record in use (overlap != 0)
    struct WallRecord
    {
        int particle;
        int wall;
        ContactHistory history;
        Vec2 force;
        double energy;
        double overlap;
    };

    double time = 0.0;
    long steps = 0;
    //- neighbour list: displacement bound since the last build, builds
    double dispBound = 0.0;
    long builds = 0;

    //- per particle
    std::vector<Vec2> x, v, f, fExt, xBuild;
    std::vector<double> radius, theta, omega, torque, torqueExt, rBuild;

    //- the neighbour list in its (sorted) order
    std::vector<PairRecord> pairs;
    std::vector<WallRecord> wallContacts;

    //- per wall: end points (walls may translate)
    std::vector<Vec2> wallA, wallB;
};

} // namespace dem
