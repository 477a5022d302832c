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
    Foam::particleShifting

Description
    Abstract base of the particle-shifting models (not in the seed paper):
    after the corrector a model may move the particles by a small amount
    that keeps their distribution uniform.  Selected by the type entry of
    the shifting dictionary of system/isphSchemes:
    \verbatim
    shifting
    {
        type        Fickian;    // Fickian (default) | none
    }
    \endverbatim
    With none the stage is skipped (active() is false).  Fickian is the
    default because still water whose walls cut the particle lattice (a
    tank rotated by 30 degrees, tests/verification/rotatedTank) blows up
    without it within 0.7 s: the particles next to such a wall, with their
    mirror images, do not complete the kernel, and only the shifting
    evens them out.

SourceFiles
    particleShifting.C
    particleShiftingNew.C

\*---------------------------------------------------------------------------*/

#ifndef particleShifting_H
#define particleShifting_H

#include "neighbourList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleShifting Declaration
\*---------------------------------------------------------------------------*/

class particleShifting
{
public:

    //- Runtime type information
    TypeName("particleShifting");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleShifting,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        particleShifting() = default;

        //- No copy construct
        particleShifting(const particleShifting&) = delete;

        //- No copy assignment
        void operator=(const particleShifting&) = delete;


    // Selectors

        //- Select from the shifting dictionary (entry type, default none;
        //  an empty dictionary selects none)
        static autoPtr<particleShifting> New(const dictionary& dict);


    //- Destructor
    virtual ~particleShifting() = default;


    // Member Functions

        //- False when the model moves nothing (the stage is skipped)
        virtual bool active() const = 0;

        //- Shift positions r for the step's neighbour list, particle
        //  volume V, velocities U, smoothing length h, spacing d0, step dt,
        //  free-surface flags, symmetry vectors and their threshold
        virtual void shift
        (
            const neighbourList& nl,
            const scalar V,
            const scalar h,
            const scalar d0,
            const scalar dt,
            const UList<vector>& U,
            const labelUList& freeSurface,
            const UList<vector>& symmetryVector,
            const scalar symmetryThreshold,
            UList<vector>& r
        ) = 0;

        //- Largest shift of the last step, over d0
        virtual scalar maxApplied() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
