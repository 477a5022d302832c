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
    maxShift d0.  Near the free surface the normal part is removed,
    dr = (I - n n) dr, so that shifting never moves water across the
    surface:
      - where the neighbourhood itself is asymmetric (|symmetry vector|
        above the free-surface symmetry threshold), n is the particle's
        own symmetry direction;
      - otherwise, where a free-surface particle is in the support
        (nearSurface tangential, the default), n is the kernel-weighted
        mean of those surface particles' symmetry directions.  The rows
        under the surface see a truncated kernel, so grad C points down
        into the water there and the full shift would lift them; in the
        stirred water of the dam case that lift expanded the water by 5 %
        in 10 s (13 % without density relaxation) and doubled the volume
        over the dam.  nearSurface full keeps the full shift there.
    It keeps the particle distribution uniform in long or violent runs; a
    case switches it on in system/isphSchemes and the log says so:

    \verbatim
    shifting
    {
        type        Fickian;    // none (default) | Fickian
        A           2;          // Lind et al.: 1 to 6
        maxShift    0.1;        // at most this fraction of d0 per step
        nearSurface tangential; // tangential (default) | full
    }
    \endverbatim

SourceFiles
    particleShifting.C

\*---------------------------------------------------------------------------*/

#ifndef particleShifting_H
#define particleShifting_H

#include "neighbourList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleShifting Declaration
\*---------------------------------------------------------------------------*/

class particleShifting
{
public:

    //- The shift under the free surface (entry nearSurface)
    enum class nearSurfaceType
    {
        tangential,     //- the normal part removed (default)
        full            //- the whole shift (before 2026-12-15)
    };

    static const Enum<nearSurfaceType> nearSurfaceTypeNames;


private:

    // Private Data

        bool active_;
        scalar A_;
        scalar maxShift_;

        //- The shift under the free surface
        nearSurfaceType nearSurface_;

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
        //  smoothing length h, spacing d0, free-surface flags, symmetry
        //  vectors and threshold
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

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
