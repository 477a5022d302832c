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
    Foam::rigidBodies

Description
    The bodies of constant/geometryDict ("bodies", optional), their place in
    the wall geometry and their restart state, written with full precision
    as <time>/uniform/bodyState (s, U, a, stopped, force of each body).

    The fluid force on a body (pressureForce) integrates the pressure over
    its faces: at quadrature points every d0/2 along each face the
    pressure is the Shepard (kernel-weighted) average of the fluid particles
    and of the mirror images across that face, whose pressure carries the
    Neumann correction, so that the average is centred on the face:

        F = - sum_faces sum_q p(x_q) n dl.

SourceFiles
    rigidBodies.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBodies_H
#define rigidBodies_H

#include "regIOobject.H"
#include "PtrList.H"
#include "rigidBody.H"
#include "cellList.H"
#include "mirrorParticles.H"
#include "SPHKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                         Class rigidBodies Declaration
\*---------------------------------------------------------------------------*/

class rigidBodies
:
    public regIOobject
{
    // Private Data

        PtrList<rigidBody> bodies_;


public:

    //- Runtime type information
    TypeName("rigidBodies");


    // Constructors

        //- Read the bodies (dict may be empty) and their restart state
        rigidBodies(const Time& runTime, const dictionary& dict, const vector& g);


    //- Destructor
    virtual ~rigidBodies() = default;


    // Member Functions

        label size() const
        {
            return bodies_.size();
        }

        bool empty() const
        {
            return bodies_.empty();
        }

        rigidBody& operator[](const label i)
        {
            return bodies_[i];
        }

        const rigidBody& operator[](const label i) const
        {
            return bodies_[i];
        }

        //- True when a body's motion depends on the fluid force
        bool anyCoupled() const;

        //- Body faces as polylines for the wall geometry
        List<wallGeometry::polyline> polylines() const;

        //- Telescopic inclines split around the bodies
        HashTable<Pair<point>> splits() const;

        //- Refuse, naming the body's dictionary (in bodiesDict): a body
        //  named like a wall, an incline that names no wall, a slide whose
        //  contacts are off its incline (wallsDict: as written), a body
        //  outside the walls' bounds or crossing a wall, a stop level below
        //  the walls, two coupled bodies on one incline, bodies that
        //  overlap
        void check
        (
            const dictionary& bodiesDict,
            const dictionary& wallsDict,
            const wallGeometry& walls
        ) const;

        //- Attach to the built walls and put them where the bodies are
        void attach(wallGeometry& walls);

        //- Pressure force on body i for the fluid pressure p and the
        //  mirror pressures pMirror (cells built on fluid and mirrors)
        vector pressureForce
        (
            const label bodyI,
            const wallGeometry& walls,
            const cellList& cells,
            const UList<vector>& rFluid,
            const UList<scalar>& p,
            const mirrorParticles& mirrors,
            const UList<scalar>& pMirror,
            const SPHKernel& kernel,
            const scalar d0
        ) const;

        //- Write the state
        virtual bool writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
