/*---------------------------------------------------------------------------*\
    CaseError.hpp -- the error of a bad lbmImb2D case: every problem found,
    one per line.  A header of its own so that the particle generators
    (particles/RandomPacking.hpp) can report an unreachable target without
    depending on the case reader (io/CaseConfig.hpp).
\*---------------------------------------------------------------------------*/
#pragma once

#include <stdexcept>

namespace lbm
{

//- Every problem found in a case, one per line
class CaseError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

} // namespace lbm
