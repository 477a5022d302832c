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
    Foam::particleSystem

Description
    The fluid particles, stored as a structure of arrays and registered with
    OpenFOAM's object registry as a lagrangian cloud.  Each array is an
    IOField registered on the cloud, so that Time::write() writes

        <time>/lagrangian/<cloud>/{position,U,p,freeSurface,origId}

    and a run started from a time that holds them reads them back
    (startFrom latestTime).  Particles have one mass m = rho d0^2 per unit
    width (2D, x-z plane; the y component of every vector is zero).

    Arrays are kept in cell order: reorder() permutes every field at once
    with scratch storage allocated once.

SourceFiles
    particleSystem.C

\*---------------------------------------------------------------------------*/

#ifndef particleSystem_H
#define particleSystem_H

#include "cloud.H"
#include "IOField.H"
#include "vectorField.H"
#include "labelField.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                       Class particleSystem Declaration
\*---------------------------------------------------------------------------*/

class particleSystem
:
    public cloud
{
    // Private Data

        //- Initial particle spacing
        const scalar d0_;

        //- Fluid density
        const scalar rho_;

        //- Positions (x, 0, z)
        IOField<vector> position_;

        //- Velocity
        IOField<vector> U_;

        //- Pressure (kinematic units are not used: Pa)
        IOField<scalar> p_;

        //- 1 for free-surface particles (Dirichlet p = 0), else 0
        IOField<label> freeSurface_;

        //- Label the particle had when it was created
        IOField<label> origId_;

        // Scratch for reorder() (grown only when the particle count grows)

            vectorField vectorScratch_;
            scalarField scalarScratch_;
            labelField labelScratch_;


    // Private Member Functions

        //- IOobject for field name, read if present at the current time
        IOobject fieldIO(const word& name) const;

        template<class Type>
        void permute(Field<Type>& fld, Field<Type>& scratch, const labelUList&);


public:

    //- Runtime type information
    TypeName("particleSystem");


    // Constructors

        //- Construct for the cloud name, reading the fields of the current
        //  time when present (see found())
        particleSystem
        (
            const Time& runTime,
            const word& cloudName,
            const scalar d0,
            const scalar rho
        );

        //- No copy construct
        particleSystem(const particleSystem&) = delete;

        //- No copy assignment
        void operator=(const particleSystem&) = delete;


    //- Destructor
    virtual ~particleSystem() = default;


    // Member Functions

        // Access

            //- Number of particles
            label size() const
            {
                return position_.size();
            }

            virtual label nParcels() const
            {
                return size();
            }

            scalar d0() const
            {
                return d0_;
            }

            scalar rho() const
            {
                return rho_;
            }

            //- Mass per unit width of every particle
            scalar mass() const
            {
                return rho_*d0_*d0_;
            }

            //- Volume per unit width m/rho
            scalar volume() const
            {
                return d0_*d0_;
            }

            const vectorField& position() const
            {
                return position_;
            }

            vectorField& position()
            {
                return position_;
            }

            const vectorField& U() const
            {
                return U_;
            }

            vectorField& U()
            {
                return U_;
            }

            const scalarField& p() const
            {
                return p_;
            }

            scalarField& p()
            {
                return p_;
            }

            const labelList& freeSurface() const
            {
                return freeSurface_;
            }

            labelList& freeSurface()
            {
                return freeSurface_;
            }

            const labelList& origId() const
            {
                return origId_;
            }


        // Edit

            //- Replace all particles by new ones at rest at the given points
            void reset(const UList<vector>& points);

            //- Reorder: new particle i is old particle newToOld[i]
            void reorder(const labelUList& newToOld);

            //- Remove the particles flagged true (keeps order)
            void remove(const boolUList& drop);


        // Check

            //- True when the fields were read at construction
            bool found() const
            {
                return position_.size() > 0;
            }

            //- Fail with a clear message when the read fields disagree
            void checkConsistency() const;

            //- Every position, velocity and pressure finite, every position
            //  in bounds; FatalIOError naming the field's file otherwise
            void checkValues(const boundBox& bounds) const;


        // Write

            //- Let OpenFOAM tools (and the VTK writer) find the fields
            virtual void writeObjects(objectRegistry& obr) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
