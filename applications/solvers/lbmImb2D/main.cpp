/*---------------------------------------------------------------------------*\
    lbmImb2D -- resolved D2Q9 lattice-Boltzmann / immersed-moving-boundary
    solver for flow through fixed or prescribed-moving disk packings.

    Usage:  lbmImb2D <case.json> [-check]
      -check  validate the case file and particles, print the chosen tau and
              dt, and stop.
    Case file keys: src/lbm/io/CaseConfig.hpp; outputs: src/lbm/CaseRunner.hpp.
    Exit status: 0 steady or maxSteps reached, 1 bad input, 2 diverged.
\*---------------------------------------------------------------------------*/
#include "CaseRunner.hpp"
#include "io/CaseConfig.hpp"
#include "io/UnitConverter.hpp"

#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "-check"))
    {
        std::cerr << "Usage: " << argv[0] << " <case.json> [-check]\n";
        return 1;
    }
    try
    {
        const lbm::CaseConfig c = lbm::readCase(argv[1]);
        if (argc == 3)
        {
            const lbm::PhysicalInput in = lbm::physicalInput(c);
            std::cout << "Case OK: " << c.nx() << " x " << c.ny()
                      << " cells, " << c.particles.size() << " particles\n"
                      << lbm::UnitConverter(in).report();
            for (const std::string& w : c.warnings)
            {
                std::cout << "Warning: " << w << "\n";
            }
            return 0;
        }
        const lbm::RunResult r = lbm::runCase(c, std::cout);
        return r.status == "diverged" ? 2 : 0;
    }
    catch (const lbm::CaseError& e)
    {
        // every line of the message names the file and the key
        std::cerr << "lbmImb2D: the case is not valid:\n" << e.what();
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    }
}
