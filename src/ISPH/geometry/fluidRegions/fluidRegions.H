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
Class
    Foam::fluidRegions

Description
    Initial fluid particles on a square lattice of spacing d0, from the
    "fluid" sub-dictionary of constant/geometryDict:

    \verbatim
    fluid
    {
        column
        {
            type    box;            // box | polygon
            min     (0 0 0);
            max     (0.1 0 0.2);
        }
        reservoir
        {
            type    polygon;        // lattice points inside the polygon
            points  ((2 0 0) (20 0 0) (20 0 1) (1 0 1));
        }
    }
    \endverbatim

    Lattice points sit at (i + 1/2) d0 from the origin of the lattice (the
    box's min corner; "origin" for polygons, default (0 0 0)).  Every
    particle must lie in the fluid domain of the walls: a region outside the
    walls is a FatalIOError naming its dictionary.

    Before a particle is made, the lattice points of the regions' bounding
    boxes are counted against the memory available (MemAvailable of
    /proc/meminfo) at bytesPerParticle (3 KB: a run takes 1.6 to 2.5 KB a
    particle with GAMG, up to 4 KB with BiCGStabILU, the mirrors
    included); a d0 too fine for the machine is a FatalIOError that gives
    the estimate and the d0 that fits.  Regions that overlap (two
    particles in one square of side d0/2) are refused.

SourceFiles
    fluidRegions.C

\*---------------------------------------------------------------------------*/

#ifndef fluidRegions_H
#define fluidRegions_H

#include "wallGeometry.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class fluidRegions Declaration
\*---------------------------------------------------------------------------*/

class fluidRegions
{
    // Private Member Functions

        //- Memory of a run, per particle, for the estimate [bytes]
        static constexpr scalar bytesPerParticle = 3072;

        //- Lattice points of spacing d0 in a region's bounding box
        static scalar latticeBound(const dictionary& dict, const scalar d0);

        //- Refuse a d0 whose particles would not fit in memory
        static void checkMemory
        (
            const dictionary& fluidDict,
            const scalar d0
        );

        //- Append the lattice points of a box region
        static void boxPoints
        (
            const dictionary& dict,
            const scalar d0,
            DynamicList<point>& pts
        );

        //- Append the lattice points inside a polygon region
        static void polygonPoints
        (
            const dictionary& dict,
            const scalar d0,
            DynamicList<point>& pts
        );

        //- Of the points from n0 on, keep those outside the bodies and
        //  not next to a wall; FatalIOError when one is outside the walls
        static void keepFluidPoints
        (
            const dictionary& dict,
            const label n0,
            const scalar d0,
            const wallGeometry& walls,
            const UList<pointField>& exclude,
            DynamicList<point>& pts
        );


public:

    //- Lattice points of all regions of fluidDict, less the points inside
    //  the exclude polygons (the bodies), checked against walls
    static pointField generate
    (
        const dictionary& fluidDict,
        const scalar d0,
        const wallGeometry& walls,
        const UList<pointField>& exclude = UList<pointField>()
    );

    //- The area a region's box or polygon covers in x-z (shoelace)
    static scalar regionArea(const dictionary& dict);

    //- Distance from p to the edges of a closed polygon
    static scalar boundaryDistance(const UList<point>& polygon, const point& p);

    //- Ray-casting point-in-polygon test in x-z
    static bool inside(const UList<point>& polygon, const point& p);

    //- The 'min' and 'max' corners of a box region, FatalIOError unless
    //  max exceeds min in x and z
    static void boxCorners(const dictionary& dict, point& lo, point& hi);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
