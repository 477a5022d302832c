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
\*---------------------------------------------------------------------------*/

#include "predictor.H"
#include "sphOperators.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::predictor::predictor(const scalar rho, const scalar nu)
:
    rho_(rho),
    nu_(nu),
    acc_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::predictor::predict
(
    const scalar dt,
    const scalar h,
    const scalar d0,
    const neighbourList& nl,
    const wallGeometry& walls,
    isphTurbulenceModel& turbulence,
    mirrorParticles& mirrors,
    particleSystem& particles
)
{
    const label n = particles.size();
    vectorField& U = particles.U();
    const scalar m = particles.mass();
    const scalar eta2 = sqr(0.1*h);

    acc_.setSize(n);
    acc_ = Zero;

    // Eq. (10)
    if (nu_ > 0)
    {
        isph::addLaplacianU(nl, m, rho_, nu_, eta2, U, mirrors.U(), acc_);
    }

    // Eqs. (3), (4), (11)
    if (turbulence.active())
    {
        turbulence.addStressDivergence
        (
            nl, mirrors, walls, m, rho_, d0, U, mirrors.U(), acc_
        );
    }

    // Eq. (5)
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        U[i] += dt*acc_[i];
    }

    // Mirrors follow u*
    mirrors.updateVelocity(walls, particles.position(), U);
}


// ************************************************************************* //
