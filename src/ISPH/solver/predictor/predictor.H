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
    Foam::predictor

Description
    The predictor of the projection step, eqs. (5), (10), (11): the
    intermediate velocity without pressure and gravity,

        u*_i = u_i + dt (nu lap u_i + (1/rho) div tau_i)

    with the laminar Laplacian of eq. (10) (sphOperators addLaplacianU,
    eta^2 = (0.1 h)^2) and the SPS stress of eqs. (3), (4), (11) when the
    turbulence model is active.  The mirrors then take the wall condition
    for u*.  Either term is skipped when it is absent (nu = 0, laminar).
    The positions move in the corrector (eq. 9).

SourceFiles
    predictor.C

\*---------------------------------------------------------------------------*/

#ifndef predictor_H
#define predictor_H

#include "particleSystem.H"
#include "neighbourList.H"
#include "mirrorParticles.H"
#include "isphTurbulenceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class predictor Declaration
\*---------------------------------------------------------------------------*/

class predictor
{
    // Private Data

        //- Density and kinematic viscosity
        const scalar rho_;
        const scalar nu_;

        //- Acceleration of the step (scratch, sized once)
        vectorField acc_;


public:

    // Constructors

        predictor(const scalar rho, const scalar nu);


    // Member Functions

        //- Replace the particles' U by u* for step dt, smoothing length h
        //  and spacing d0; update the mirrors' velocities
        void predict
        (
            const scalar dt,
            const scalar h,
            const scalar d0,
            const neighbourList& nl,
            const wallGeometry& walls,
            isphTurbulenceModel& turbulence,
            mirrorParticles& mirrors,
            particleSystem& particles
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
