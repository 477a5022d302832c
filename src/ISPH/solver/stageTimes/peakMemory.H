/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    This file is part of libISPH.

    libISPH is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.

    libISPH is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    (the file LICENSE) for more details.
-------------------------------------------------------------------------------
-------------------------------------------------------------------------------
Function
    Foam::peakResidentMB

Description
    The peak resident memory of this process in MB (VmHWM of
    /proc/self/status; 0 where that is not available).

SourceFiles
    peakMemory.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef peakMemory_H
#define peakMemory_H

#include "scalar.H"
#include <fstream>
#include <string>

namespace Foam
{

inline scalar peakResidentMB()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key)
    {
        if (key == "VmHWM:")
        {
            double kB = 0;
            status >> kB;
            return kB/1024;
        }
        status.ignore(256, '\n');
    }
    return 0;
}

} // End namespace Foam

#endif

// ************************************************************************* //
