/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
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
