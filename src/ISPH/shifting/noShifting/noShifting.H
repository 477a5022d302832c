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
    Foam::particleShiftings::none

Description
    No particle shifting (the default, and the seed paper's scheme): the
    stage is skipped.
    \verbatim
    shifting
    {
        type        none;
    }
    \endverbatim

SourceFiles
    noShifting.C

\*---------------------------------------------------------------------------*/

#ifndef noShifting_H
#define noShifting_H

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleShiftings
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public particleShifting
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        explicit none(const dictionary&)
        {}


    // Member Functions

        bool active() const
        {
            return false;
        }

        void shift
        (
            const neighbourList&,
            const scalar,
            const scalar,
            const scalar,
            const scalar,
            const UList<vector>&,
            const labelUList&,
            const UList<vector>&,
            const scalar,
            UList<vector>&
        )
        {}

        scalar maxApplied() const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleShiftings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
