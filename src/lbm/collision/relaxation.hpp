/*---------------------------------------------------------------------------*\
    relaxation.hpp -- tau <-> viscosity (seed Eq. 13, lattice units) and the
    TRT odd rate from the magic parameter
        Lambda = (1/omega+ - 1/2)(1/omega- - 1/2)
    (Ginzburg, Verhaeghe & d'Humieres, Commun. Comput. Phys. 3 (2008) 427).
    Lambda = 3/16 puts half-way bounce-back walls exactly half-way for
    Poiseuille flow independently of tau; Lambda = 1/4 is the most stable.

    Default Lambda = 0.01 (the BGK value at tau = 0.6): the Noble-Torczynski
    weighting of Eq. 15 was derived for BGK, and its drag error grows with
    Lambda of the fluid around the disks (measured in validation/squareArray).
    A fixed Lambda still makes steady solutions independent of tau.
\*---------------------------------------------------------------------------*/
#pragma once

namespace lbm
{

//- Default TRT magic parameter of the solver (see the header)
constexpr double defaultMagicParameter = 0.01;

//- Lattice kinematic viscosity of relaxation time tau, Eq. 13 with h=dt=1
inline double viscosityFromTau(double tau) { return (tau - 0.5) / 3.0; }

//- Relaxation time of lattice viscosity nu
inline double tauFromViscosity(double nu) { return 3.0 * nu + 0.5; }

//- Odd (antisymmetric) relaxation rate of TRT for tau and Lambda
inline double trtOmegaMinus(double tau, double Lambda)
{
    return 1.0 / (Lambda / (tau - 0.5) + 0.5);
}

} // namespace lbm
