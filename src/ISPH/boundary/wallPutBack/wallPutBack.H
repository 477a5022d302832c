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
    Foam::wallPutBack

Description
    After the corrector: a particle whose step crossed a wall goes back to
    the fluid side.  The crossing is found in the frame of the wall (a
    body's wall moves by dt U_wall), within the segment; the particle is
    put 0.05 d0 in front of the wall line and loses its velocity into the
    wall (relative to the wall's).

    Near a concave corner the solid is all that lies behind either wall
    line, and a particle can get there past the end of both segments (a
    slide's front corner sweeping down its incline over a particle) or be
    put back off one line to behind the other: alternate projections onto
    the fluid wedge (it is convex), at most four, put it back in.

    The put-back uses the walls that the mirrors use (wallGeometry): a
    segment shrunk to nothing (wallGeometry::shrunk: a telescopic piece
    when a slide stops with its front on the bed) is no wall, and a corner
    that wallGeometry::updateCorners has dropped (the second corner of
    such a piece, bridged by the one before it) puts nothing back.  The
    shrunk piece has only a round-off direction: its dropped corner would
    throw the water within reach of it onto the bed and, step after step,
    into the corner, where the particles pile up on one point, which no
    SPH force can part, until the PPE gives them an unbounded pressure
    (tests/verification/slideAtToe).  check() judges by the same walls
    (wallGeometry::inFluid passes over a shrunk piece and dropped corners).
    The rule has no entries.

    The log names the walls and counts the particles put back per wall.
    With checkParticles (system/isphSolution, for tests) check() stops the
    run when a particle is behind a wall or inside a body.

SourceFiles
    wallPutBack.C

\*---------------------------------------------------------------------------*/

#ifndef wallPutBack_H
#define wallPutBack_H

#include "wallGeometry.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class wallPutBack Declaration
\*---------------------------------------------------------------------------*/

class wallPutBack
{
    // Private Data

        //- Particles put back per named wall in the last step
        labelList wallHits_;


    // Private Member Functions

        //- Put back a particle (r, U) whose step from r0 crossed a wall
        //  segment, to gap in front of it; returns the crossings
        label crossings
        (
            const scalar dt,
            const scalar gap,
            const wallGeometry& walls,
            const vector& r0,
            vector& r,
            vector& U
        );

        //- Put back a particle behind both lines of a concave corner
        //  within sqrt(reach2); returns the corners that moved it
        label corners
        (
            const scalar gap,
            const scalar reach2,
            const wallGeometry& walls,
            vector& r,
            vector& U
        );


public:

    // Constructors

        wallPutBack() = default;


    // Member Functions

        //- Put back the particles (positions r, velocities U) whose step
        //  from r0 over dt crossed a wall; spacing d0; a concave corner
        //  acts on the particles within reach (2h) of it.  Logs and
        //  returns the count.
        label apply
        (
            const scalar dt,
            const scalar d0,
            const scalar reach,
            const wallGeometry& walls,
            const UList<vector>& r0,
            UList<vector>& r,
            UList<vector>& U
        );

        //- FatalError if a particle at r, within the walls' bounds, is
        //  behind a wall or inside a body (at time t)
        static void check
        (
            const wallGeometry& walls,
            const UList<vector>& r,
            const scalar t
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
