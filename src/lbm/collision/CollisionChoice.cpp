// Collision operator by name (CollisionChoice.hpp)
#include "collision/CollisionChoice.hpp"

#include <stdexcept>

namespace lbm
{

Collision makeCollision(const std::string& name, double tau, double Lambda)
{
    if (!(tau > 0.5))
    {
        throw std::invalid_argument("tau must be > 0.5");
    }
    if (name == "BGK")
    {
        return Bgk(tau);
    }
    if (name == "TRT")
    {
        if (!(Lambda > 0.0))
        {
            throw std::invalid_argument("TRT Lambda must be > 0");
        }
        return Trt(tau, Lambda);
    }
    throw std::invalid_argument
    (
        "unknown collision '" + name + "' (valid: BGK, TRT)"
    );
}

} // namespace lbm
