/*---------------------------------------------------------------------------*\
    CollisionChoice.hpp -- the collision operator of a run, chosen by name
    (LatticeSetup::collision) and checked.
\*---------------------------------------------------------------------------*/
#pragma once

#include "collision/Bgk.hpp"
#include "collision/Trt.hpp"

#include <string>
#include <variant>

namespace lbm
{

using Collision = std::variant<Bgk, Trt>;

//- "BGK" or "TRT" with relaxation time tau (> 1/2; TRT: the even one) and
//  the TRT magic parameter Lambda (> 0); throws std::invalid_argument
Collision makeCollision(const std::string& name, double tau, double Lambda);

} // namespace lbm
