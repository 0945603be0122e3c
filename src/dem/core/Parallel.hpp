/*---------------------------------------------------------------------------*\
    Parallel.hpp -- parallelFor(n, body): an OpenMP static-schedule loop for
    long loops, a plain loop for short ones (GOMP starts up a team even
    with a false if-clause).  Bodies must only write their own index's
    data, so the result does not depend on the branch or on the thread
    count.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/Types.hpp"

namespace dem
{

template<class Body>
inline void parallelFor(int n, Body&& body)
{
#ifdef _OPENMP
    if (n > ompMinItems)
    {
        #pragma omp parallel for schedule(static)
        for (int i = 0; i < n; ++i)
        {
            body(i);
        }
        return;
    }
#endif
    for (int i = 0; i < n; ++i)
    {
        body(i);
    }
}

} // namespace dem
