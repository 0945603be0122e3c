/*---------------------------------------------------------------------------*\
    dem/io/StateFile -- a SimulationState as a folder of CSV files

Description
    writeState(dir, s, extras) writes into dir (created if missing):
        particles.csv      x,y,vx,vy,r,theta,omega,fx,fy,torque,fExt_x,
                           fExt_y,torqueExt,xBuild,yBuild,rBuild
        pairs.csv          i,j,tangential,rolling,fx,fy,torque_i,torque_j,
                           energy   (the neighbour list, in its order)
        wallContacts.csv   particle,wall,tangential,rolling,fx,fy,energy,
                           overlap
        walls.csv          a_x,a_y,b_x,b_y
        state.csv          name,value: time, steps, dispBound, builds, the
                           row counts, and the caller's extras
    Numbers are written in the shortest form that reads back as the same
    double (std::to_chars), so a state read back is bitwise the state
    written.  Each file is written atomically and state.csv last: a folder
    without state.csv is an interrupted write, never a state.

    readState(dir, extras) reads it back; anything missing, malformed or
    inconsistent (row counts) is an InputError naming the file, the line
    and the column.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SimulationState.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dem
{

//- The name of the file whose presence marks a complete state folder
inline const char* stateMarkerFile() { return "state.csv"; }

void writeState
(
    const std::string& dir,
    const SimulationState& s,
    const std::vector<std::pair<std::string, double>>& extras = {}
);

//- extras (optional): every state.csv entry by name, the extras included
SimulationState readState
(
    const std::string& dir,
    std::map<std::string, double>* extras = nullptr
);

} // namespace dem
