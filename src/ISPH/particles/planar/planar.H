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
Namespace
    Foam::isph

Description
    The 2D projection: the solver works in the x-z plane of OpenFOAM's
    vectors, and every position, velocity, force and direction has a zero
    y component.  planar(v) is the one place that sets it.

\*---------------------------------------------------------------------------*/

#ifndef planar_H
#define planar_H

#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace isph
{

//- Set the y component of v to zero (the x-z plane of the 2D solver)
inline void makePlanar(vector& v)
{
    v.y() = 0;
}

//- v projected onto the x-z plane
inline vector planar(const vector& v)
{
    return vector(v.x(), 0, v.z());
}

} // End namespace isph
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
