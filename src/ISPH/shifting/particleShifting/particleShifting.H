/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Class
    Foam::particleShifting

Description
    Optional Fickian particle shifting (Lind et al. 2012, J. Comput. Phys.
    231; Skillen et al. 2013), not in the seed paper: after the corrector
    each particle moves by

        dr_i = -D grad C_i,   D = A h |u_i| dt,   grad C_i = sum_j V_j grad W_ij

    (fluid and mirror neighbours: walls push particles off), limited to
    maxShift d0.  Where the neighbourhood is asymmetric (free surface and
    the particles next to it, |symmetry vector| above the free-surface
    symmetry threshold) the normal part is removed, dr = (I - n n) dr, so
    that shifting never moves the surface.  It keeps the particle
    distribution uniform in long or violent runs; a case switches it on in
    system/isphSchemes and the log says so:

    \verbatim
    shifting
    {
        type        Fickian;    // none (default) | Fickian
        A           2;          // Lind et al.: 1 to 6
        maxShift    0.1;        // at most this fraction of d0 per step
    }
    \endverbatim

SourceFiles
    particleShifting.C

\*---------------------------------------------------------------------------*/

#ifndef particleShifting_H
#define particleShifting_H

#include "neighbourList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleShifting Declaration
\*---------------------------------------------------------------------------*/

class particleShifting
{
    // Private Data

        bool active_;
        scalar A_;
        scalar maxShift_;

        //- Largest shift of the last step, over d0
        scalar maxApplied_;


public:

    // Constructors

        //- Construct from the shifting dictionary (may be empty: off)
        explicit particleShifting(const dictionary& dict);


    // Member Functions

        bool active() const
        {
            return active_;
        }

        //- Shift positions r for the step's neighbour list, velocities U,
        //  smoothing length h, spacing d0, symmetry vectors and threshold
        void shift
        (
            const neighbourList& nl,
            const scalar V,
            const scalar h,
            const scalar d0,
            const scalar dt,
            const UList<vector>& U,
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

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
