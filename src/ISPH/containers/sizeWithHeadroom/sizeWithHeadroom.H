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
Function
    Foam::sizeWithHeadroom

Description
    Set the size of a DynamicList or DynamicField to n, growing its
    capacity, when n exceeds it, to n + n/16 rather than to twice the old
    capacity (OpenFOAM's DynamicList::setSize).  The lists of a time step
    (pairs, matrix entries, mirrors, solver vectors) change by a few per
    cent from one step to the next: doubling would leave up to half of
    their memory unused for the rest of the run, the headroom keeps it to
    a sixteenth and still makes growth rare.

SourceFiles
    sizeWithHeadroom.H

\*---------------------------------------------------------------------------*/

#ifndef sizeWithHeadroom_H
#define sizeWithHeadroom_H

#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class DynamicListType>
inline void sizeWithHeadroom(DynamicListType& list, const label n)
{
    if (n > list.capacity())
    {
        list.setCapacity(n + n/16);
    }
    list.setSize(n);
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
