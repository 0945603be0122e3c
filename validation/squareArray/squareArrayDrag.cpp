/*---------------------------------------------------------------------------*\
    squareArrayDrag -- the IMB's accuracy on creeping flow through periodic
    square arrays of disks against Sangani & Acrivos (1982), Table 1
    (src/lbm/analysis/SquareArray.hpp).

    Usage: squareArrayDrag --d 20 --c 0.05,0.1,0.2,0.3 --tau 0.6
                           [--collision TRT] [--Lambda 0.01] [--translate]
                           [--perSide 2] [--header]
    Prints one CSV row per solid fraction: d/h, c, tau, collision, Lambda,
    translate, period L, F*, the reference, the relative error, steps,
    converged, and F* from Guo's velocity on the mid-gap column (with its
    error; fixed arrays).
\*---------------------------------------------------------------------------*/
#include "analysis/SquareArray.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

int main(int argc, char** argv)
{
    CLI::App app{"IMB drag of periodic square arrays vs Sangani & Acrivos"};
    double dh = 20.0;
    std::vector<double> cs{0.05, 0.1, 0.2, 0.3};
    double tau = 0.6;
    std::string collision = "TRT";
    double Lambda = lbm::defaultMagicParameter;
    bool translate = false;
    bool header = false;
    int perSide = 1;
    app.add_option("--d", dh, "disk diameter in lattice cells")
        ->check(CLI::PositiveNumber);
    app.add_option("--c", cs, "solid fractions")->delimiter(',');
    app.add_option("--tau", tau, "relaxation time")
        ->check(CLI::Range(0.5001, 10.0));
    app.add_option("--collision", collision)
        ->check(CLI::IsMember({"BGK", "TRT"}));
    app.add_option("--Lambda", Lambda, "TRT magic parameter");
    app.add_option("--perSide", perSide, "disks per side (supercell)")
        ->check(CLI::PositiveNumber);
    app.add_flag("--translate", translate,
                 "disks move through fluid at rest (Galilean check)");
    app.add_flag("--header", header, "print the CSV header");
    CLI11_PARSE(app, argc, argv);

    if (header)
    {
        std::cout << "d_h,c,tau,collision,Lambda,translate,"
                     "L,Fstar,FstarSA,error,steps,converged,FstarGap,errorGap\n";
    }
    std::vector<double> refs;
    try
    {
        for (double c : cs) { refs.push_back(lbm::sanganiAcrivosSquare(c)); }
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << "squareArrayDrag: --c: " << e.what() << "\n";
        return 2;
    }
    for (std::size_t k = 0; k < cs.size(); ++k)
    {
        const double c = cs[k];
        lbm::SquareArraySetup s;
        // Period from the diameter: pi (d/2)^2 = c L^2
        s.L = static_cast<int>(std::lround(0.5 * dh * std::sqrt(M_PI / c)));
        s.c = c;
        s.perSide = perSide;
        s.translate = translate;
        s.lattice.tau = tau;
        s.lattice.collision = collision;
        s.lattice.Lambda = Lambda;
        const lbm::SquareArrayResult r = lbm::squareArrayDrag(s);
        const double ref = refs[k];
        std::printf("%.2f,%.2f,%.3f,%s,%.5f,%d,%d,%.5f,%.2f,%+.5f,%ld,%d,"
                    "%.5f,%+.5f\n",
                    r.dCells, c, tau, collision.c_str(), Lambda,
                    translate ? 1 : 0, s.L, r.Fstar, ref, r.Fstar / ref - 1.0,
                    r.steps, r.converged ? 1 : 0, r.FstarGap,
                    translate ? 0.0 : r.FstarGap / ref - 1.0);
        std::fflush(stdout);
    }
    return 0;
}
