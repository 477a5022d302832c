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
    Foam::particleShiftings::Fickian

Description
    Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231;
    Skillen et al. 2013), not in the seed paper: after the corrector each
    particle moves by

        dr_i = -D grad C_i,   D = A h |u_i| dt,   grad C_i = sum_j V_j grad W_ij

    (fluid and mirror neighbours: walls push particles off), limited to
    maxShift d0.  Near the free surface the normal part is removed,
    dr = (I - n n) dr, so that shifting never moves water across the
    surface:
      - where the neighbourhood itself is asymmetric (|symmetry vector|
        above the free-surface symmetry threshold), n is the particle's
        own symmetry direction;
      - otherwise, where a free-surface particle is in the support, n is
        the kernel-weighted mean of those surface particles' symmetry
        directions.  The rows under the surface see a truncated kernel, so
        grad C points down into the water there, and the full shift would
        lift them and expand the water.
    It keeps the particle distribution uniform in long or violent runs
    (the landslide tutorials switch it on):

    \verbatim
    shifting
    {
        type        Fickian;
        A           6;          // Lind et al.: 1 to 6
        maxShift    0.2;        // at most this fraction of d0 per step
    }
    \endverbatim

SourceFiles
    FickianShifting.C

\*---------------------------------------------------------------------------*/

#ifndef FickianShifting_H
#define FickianShifting_H

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleShiftings
{

/*---------------------------------------------------------------------------*\
                          Class Fickian Declaration
\*---------------------------------------------------------------------------*/

class Fickian
:
    public particleShifting
{
    // Private Data

        scalar A_;
        scalar maxShift_;

        //- Largest shift of the last step, over d0
        scalar maxApplied_;


public:

    //- Runtime type information
    TypeName("Fickian");


    // Constructors

        //- Construct from the shifting dictionary
        explicit Fickian(const dictionary& dict);


    // Member Functions

        bool active() const
        {
            return true;
        }

        void shift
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
        );

        scalar maxApplied() const
        {
            return maxApplied_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleShiftings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
