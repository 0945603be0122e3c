/*---------------------------------------------------------------------------*\
Function
    io::physicalMemoryBytes

Description
    The machine's physical memory in bytes (0 if the system does not say):
    the one query the size checks of lbmImb2D's case reader and of the
    packing generator compare a request against, before allocating.

    Header-only, so that the wmake build of the DEM core (libdem2D, which
    takes io's headers but not its library) has it too.
\*---------------------------------------------------------------------------*/
#pragma once

#include <unistd.h>

namespace io
{

inline double physicalMemoryBytes()
{
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && pageSize > 0 ? double(pages)*double(pageSize) : 0.0;
}

} // namespace io
