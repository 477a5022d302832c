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
    Foam::surfaceWallContact

Description
    The reaction of a wall on a sparse surface particle lying on it.

    The PPE holds an inner particle off a wall: its mirror images carry its
    pressure plus the Neumann offset (mirrorParticles), and a particle that
    comes closer than its lattice distance d0/2 over-fills its number
    density, which raises its pressure.  A particle whose support is too
    sparse for a PPE row (freeSurfaceDetector: flag 2, isolatedThreshold or
    sparseFluidFraction) has the Dirichlet pressure instead, and nothing
    stops gravity from pulling it into a wall under it.  A film of spray on
    a bed then sinks step by step until wallPutBack sets it 0.05 d0 in
    front of the wall; when it gathers neighbours and turns inner, its
    image 0.1 d0 away gives its row a large density error and the PPE a
    pulse (1.7e4 Pa in tests/verification/slideAtToe, where the
    hydrostatic pressure is 2,450 Pa).

    The wall's reaction is a contact at the lattice distance: a sparse
    surface particle i closer than d0/2 to a wall segment (in front of it,
    its foot within the segment) loses its velocity into the wall relative
    to the wall's,

        u_n = (u_i - U_wall).n < 0:   u_i -= u_n n,

    with n the wall's normal into the fluid (an inelastic contact, as water
    meeting a wall), and goes back to d0/2 along n.  It keeps its velocity
    along the wall, and a particle moving away from the wall keeps that
    too.  Particles with a PPE row, and particles d0/2 or more from every
    wall, are not touched, so still water and every flow that the PPE
    resolves are unchanged.  The walls are those of the start of the step
    (the mirrors' walls); a segment shrunk to nothing (a telescopic piece,
    wallGeometry::shrunk) is no wall.  It has no entries; it runs after the
    corrector, as a part of that stage (isphSolver).

SourceFiles
    surfaceWallContact.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceWallContact_H
#define surfaceWallContact_H

#include "wallGeometry.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class surfaceWallContact Declaration
\*---------------------------------------------------------------------------*/

class surfaceWallContact
{
public:

    // Member Functions

        //- Apply the contact to the sparse surface particles (surface[i]
        //  == freeSurfaceDetector::sparse) at positions r with velocities U, for the walls at the
        //  start of the step; spacing d0.  Returns the number of particles
        //  it acted on.
        static label apply
        (
            const scalar d0,
            const wallGeometry& walls,
            const labelUList& surface,
            UList<vector>& r,
            UList<vector>& U
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
