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
    The sink: particles that left the domain are removed and counted, and
    the log says how many and how much water that is.  The domain is the
    walls' bounding box widened by a kernel support at the sides and the
    bottom and by its own height above (splashes over an open flume fall
    back); a particle with a non-finite position has left it too.  Nothing
    is removed in a case without walls.

SourceFiles
    particleSink.C

\*---------------------------------------------------------------------------*/

#ifndef particleSink_H
#define particleSink_H

#include "particleSystem.H"
#include "wallGeometry.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class particleSink Declaration
\*---------------------------------------------------------------------------*/

class particleSink
{
    // Private Data

        //- Particles removed since the start of this run
        label nRemoved_;

        //- Scratch flags, sized once
        boolList drop_;


public:

    // Constructors

        particleSink()
        :
            nRemoved_(0),
            drop_()
        {}


    // Member Functions

        //- Remove the particles outside the domain of the walls for the
        //  kernel support; returns the count removed in this call
        label apply
        (
            const wallGeometry& walls,
            const scalar support,
            particleSystem& particles
        );

        //- Particles removed since the start of this run
        label nRemoved() const
        {
            return nRemoved_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
