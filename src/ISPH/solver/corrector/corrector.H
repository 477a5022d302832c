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
    Foam::corrector

Description
    The corrector of the projection step, eqs. (7), (9):

        u_i(n+1) = u*_i + dt (g - (grad p/rho)_i)
        r_i(n+1) = r_i(n) + dt (u_i(n) + u_i(n+1))/2

    with the pressure gradient of eq. (12) or its corrected form, chosen per
    particle by the pressureGradient entry of system/isphSchemes
    (pressureGradientScheme), and the mirror pressures from the Neumann
    rule (mirrorPressures).  The result is projected onto the x-z plane.

SourceFiles
    corrector.C

\*---------------------------------------------------------------------------*/

#ifndef corrector_H
#define corrector_H

#include "pressureGradientScheme.H"
#include "particleSystem.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class corrector Declaration
\*---------------------------------------------------------------------------*/

class corrector
{
public:

    //- What the step did, for the time-step limits
    struct result
    {
        //- Largest speed after the step
        scalar Umax = 0;

        //- Largest |u(n+1) - u(n)|/dt
        scalar accMax = 0;

        //- Largest pressure that acted through eq. (12)
        scalar pSymmetric = 0;
    };


private:

    // Private Data

        const vector g_;
        const scalar rho_;

        pressureGradientScheme gradient_;

        // Scratch, sized once

            DynamicField<scalar> pMirror_;
            vectorField gradP_;


    // Private Member Functions

        //- Print the particle that had the largest pressure of eq. (12)
        //  (debug switch of pressureGradientScheme)
        void reportSymmetricPressure
        (
            const scalar pSymmetric,
            const neighbourList& nl,
            const UList<vector>& r0,
            const particleSystem& particles
        ) const;


public:

    // Constructors

        //- Construct for gravity g and density rho, the pressure gradient
        //  from system/isphSchemes
        corrector(const vector& g, const scalar rho, const dictionary& schemes);


    // Member Functions

        const pressureGradientScheme& gradient() const
        {
            return gradient_;
        }

        //- Eqs. (7), (9) for step dt from the state (r0, U0) of the step
        //  start; the particles hold u* and the new pressure
        result correct
        (
            const scalar dt,
            const neighbourList& nl,
            const mirrorParticles& mirrors,
            const UList<vector>& r0,
            const UList<vector>& U0,
            particleSystem& particles
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
