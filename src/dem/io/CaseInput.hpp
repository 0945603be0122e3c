/*---------------------------------------------------------------------------*\
Class
    dem::CaseInput

Description
    Reads a DEM case from JSON (nlohmann-json) into a ready Simulation,
    validating every key (the schema of src/io/caseSchema.hpp): unknown
    keys are reported with the closest valid name, values are type- and
    range-checked with their path named (e.g.
    "contactLaws[0].restitution"), material names are resolved, and
    initial particles that overlap by more than overlapTolerance (relative
    to the smaller diameter) are reported by index.  Every problem found
    is reported at once, one line each (the key problems first, then those
    of the values read).

Usage
    \verbatim
    {
        "domain":   { "min": [0, 0], "max": [0.08, 0.02],
                      "periodic": [false, true] },
        "gravity":  [0, -9.81],
        "depth":    1.0,
        "timeStep": 2e-6,
        "endTime":  0.01,
        "materials": [ { "name": "glass", "density": 2500 } ],
        "contactLaws": [
            { "materials": ["glass", "glass"],
              "model": "linearSpringDashpot",
              "collisionTime": 1e-4, "restitution": 0.5,
              "friction": 0.3 } ],
        "walls": [
            { "type": "halfPlane", "point": [0, 0], "normal": [1, 0] },
            { "type": "segment", "a": [0.08, 0], "b": [0.08, 0.02] } ],
        "particles": { "file": "pack.csv", "material": "glass" },
        "output": { "directory": "out", "interval": 1e-3,
                    "csv": true, "hdf5": true }
    }
    \endverbatim
    Contact law keys: model (linearSpringDashpot | hertzMindlin),
    restitution (0, 1], friction >= 0, rollingFriction >= 0,
    tangentialDamping (bool), noAttraction (bool); linear: stiffness [N/m]
    or collisionTime [s] (with the pair's lightest particles as reference
    mass), tangentialStiffnessRatio (default 1/3, the disk value);
    hertzMindlin (2D line contact, see ContactLaw.hpp): youngsModulus [Pa],
    poissonRatio (default 0.3).  Particles: "file"
    (CSV with a header naming x, y, d; other columns ignored, particles
    start at rest) or "list" ([[x, y, d], ...]), "material".

SourceFiles
    CaseInput.cpp
\*---------------------------------------------------------------------------*/
#pragma once

#include "Simulation.hpp"

#include "caseSchema.hpp"

#include <string>
#include <vector>

namespace dem
{

struct OutputSettings
{
    std::string directory = "demOutput";
    //- output interval [s] (<= 0: only at the end)
    double interval = 0.0;
    bool csv = true;
    bool hdf5 = false;
};


struct CaseInput
{
    Simulation sim;
    double endTime = 0.0;
    OutputSettings output;
    std::vector<std::string> materialNames;
    //- overlapping initial pairs tolerated up to this fraction of d
    double overlapTolerance = 1e-6;

    //- Parse and validate; throws InputError listing every problem, one
    //  line each with its key path (and fileName first, when given)
    static CaseInput fromJson(const std::string& text,
        const std::string& baseDir = ".", const std::string& fileName = "");
    static CaseInput fromFile(const std::string& file);
};


//- Levenshtein distance and the closest of candidates to a name (for
//  "did you mean"; src/io/caseSchema.hpp)
using io::editDistance;
using io::closestName;

} // namespace dem
