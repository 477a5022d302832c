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
    Foam::ppeSource

Description
    The source of the pressure Poisson equation, eqs. (8), (13): the
    divergence of u* (fluid and the mirrors' free-slip velocities),

        (div u*)_i = sum_j V (u*_j - u*_i) . grad W_ij

    and, with densityRelaxation gamma > 0, the density-error term
    (Shao & Lo 2003; Asai et al. 2012)

        gamma (n0 - n_i)/(n0 dt)

    added to it for the particles that are not on the surface and whose
    |symmetry vector| is below densityRelaxationSymmetry; n_i is the number
    density with mirrors (freeSurfaceDetector), n0 that of an interior
    particle of the d0 lattice.  The term keeps the particle density from
    drifting.  The rows just under a flat free surface pass the symmetry
    test with a truncated kernel, so the term also draws them towards the
    surface and the top rows stay packed.

    Entries of system/isphSchemes:
    \verbatim
    densityRelaxation           0.02;   // gamma, 0 (off) to 1
    densityRelaxationSymmetry   0.02;   // where |symmetry vector| is below
    \endverbatim

SourceFiles
    ppeSource.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSource_H
#define ppeSource_H

#include "neighbourList.H"
#include "mirrorParticles.H"
#include "freeSurfaceDetector.H"
#include "SPHKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class ppeSource Declaration
\*---------------------------------------------------------------------------*/

class ppeSource
{
    // Private Data

        //- Relaxation of number-density errors (gamma)
        const scalar densityRelaxation_;

        //- It applies where |symmetry vector| is below this
        const scalar densityRelaxationSymmetry_;

        //- Number density of an interior particle of the d0 lattice
        const scalar numberDensity0_;


public:

    // Constructors

        //- Construct from system/isphSchemes for the kernel, spacing d0
        //  and particle volume V
        ppeSource
        (
            const dictionary& schemes,
            const SPHKernel& kernel,
            const scalar d0,
            const scalar V
        );


    // Member Functions

        //- Number density sum_j V W(|r_ij|) of an interior lattice particle
        static scalar latticeNumberDensity
        (
            const SPHKernel& kernel,
            const scalar d0,
            const scalar V
        );

        scalar numberDensity0() const
        {
            return numberDensity0_;
        }

        //- The source for step dt into divU (sized by the caller), for the
        //  velocities U (u*), the mirrors' free-slip velocities, the
        //  particle volume V, the free-surface flags and the detector of
        //  the step
        void compute
        (
            const scalar dt,
            const scalar V,
            const neighbourList& nl,
            const mirrorParticles& mirrors,
            const UList<vector>& U,
            const labelUList& surface,
            const freeSurfaceDetector& detector,
            scalarField& divU
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
