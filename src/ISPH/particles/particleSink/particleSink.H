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
    Foam::particleSink

Description
    The sink: particles that left the domain, or that entered one of the
    sink regions of constant/geometryDict, are removed and counted, and the
    log says how many and how much water that is.

    The domain is the walls' bounding box widened by a kernel support at the
    sides and the bottom and by its own height above (splashes over an open
    flume fall back); a particle with a non-finite position has left it too.
    Nothing leaves the domain in a case without walls.

    Sink regions (optional) take water out where what happens to it no
    longer matters to the flow being studied, such as the water that has
    gone over a dam's crest and falls down its downstream face: it would
    set the time step (it is the fastest water of the run) and it cannot act
    back on the reservoir once over the crest.  A function object that
    counts the particles (overtopping) sees a particle removed as gone from
    where it was last seen.

    \verbatim
    sinks
    {
        downstream
        {
            type    polygon;        // box | polygon (x-z points)
            points  ((7.2 0 0.5) (9 0 0.5) (9 0 -0.1) (7.2 0 -0.1));
        }
        outlet
        {
            type    box;
            min     (9 0 -0.1);
            max     (9.5 0 1);
        }
    }
    \endverbatim

    A sink region that holds fluid particles of the initial fluid regions
    is a FatalIOError naming the region: it would take water that has not
    moved.  On a restart, the particles a new sink region holds are removed
    in the first step.

SourceFiles
    particleSink.C

\*---------------------------------------------------------------------------*/

#ifndef particleSink_H
#define particleSink_H

#include "particleSystem.H"
#include "wallGeometry.H"
#include "boolList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class particleSink Declaration
\*---------------------------------------------------------------------------*/

class particleSink
{
    // Private Data

        //- The sinks dictionary (for its name and line in errors)
        dictionary dict_;

        //- Names of the sink regions
        wordList names_;

        //- Their polygons in the x-z plane, and bounding boxes
        List<pointField> polygons_;
        List<boundBox> bounds_;

        //- Particles removed since the start of this run: left the domain
        label nLeft_;

        //- ... and per sink region
        labelList nSunk_;

        //- Scratch: 0 kept, 1 left the domain, 2 + r in region r
        labelList drop_;
        boolList remove_;
        labelList nSunkStep_;


    // Private Member Functions

        //- The polygon of one region dictionary
        static pointField readRegion(const dictionary& dict);

        //- Region of a position (its index), or -1
        label region(const vector& r) const;


public:

    // Constructors

        //- Construct with no sink regions
        particleSink();

        //- Construct from the optional sinks dictionary of geometryDict
        explicit particleSink(const dictionary& sinksDict);


    // Member Functions

        //- Number of sink regions
        label nRegions() const
        {
            return names_.size();
        }

        //- FatalIOError if a sink region holds any of these positions
        //  (the fluid particles made from the fluid regions)
        void checkEmpty(const UList<vector>& r) const;

        //- Remove the particles outside the domain of the walls for the
        //  kernel support or inside a sink region; returns the count
        //  removed in this call
        label apply
        (
            const wallGeometry& walls,
            const scalar support,
            particleSystem& particles
        );

        //- Particles removed since the start of this run
        label nRemoved() const
        {
            label n = nLeft_;
            for (const label k : nSunk_)
            {
                n += k;
            }
            return n;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
