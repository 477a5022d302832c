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

#include "corrector.H"
#include "mirrorPressures.H"
#include "planar.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::corrector::corrector
(
    const vector& g,
    const scalar rho,
    const dictionary& schemes
)
:
    g_(g),
    rho_(rho),
    gradient_(schemes),
    pMirror_(),
    gradP_()
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::corrector::reportSymmetricPressure
(
    const scalar pSymmetric,
    const neighbourList& nl,
    const UList<vector>& r0,
    const particleSystem& particles
) const
{
    // The first particle (in storage order) that had the largest pressure
    // of eq. (12): the same on any number of threads
    const scalarField& p = particles.p();
    const labelList& surface = particles.freeSurface();
    label i = 0;
    while (i < p.size() && p[i] != pSymmetric)
    {
        ++i;
    }
    if (i == p.size())
    {
        return;
    }

    label nMirror = 0;
    label nSurface = 0;
    for (const label pairI : nl.pairs(i))
    {
        const label j = nl.j(pairI);
        if (nl.isMirror(j))
        {
            ++nMirror;
        }
        else if (surface[j])
        {
            ++nSurface;
        }
    }
    Info<< "pressureGradientScheme: largest eq. (12) pressure "
        << pSymmetric << " Pa (sqrt(p/rho) " << std::sqrt(pSymmetric/rho_)
        << " m/s) at particle " << i << ' ' << r0[i] << ": "
        << nl.nNeighbours(i) - nMirror << " fluid neighbours ("
        << nSurface << " on the surface), " << nMirror << " mirrors"
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::corrector::result Foam::corrector::correct
(
    const scalar dt,
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const UList<vector>& r0,
    const UList<vector>& U0,
    particleSystem& particles
)
{
    const label n = particles.size();
    vectorField& U = particles.U();
    vectorField& r = particles.position();

    isph::mirrorPressures(mirrors, particles.p(), pMirror_);

    gradP_.setSize(n);

    result res;
    res.pSymmetric = gradient_.compute
    (
        nl,
        mirrors,
        particles.freeSurface(),
        particles.mass(),
        particles.volume(),
        rho_,
        particles.p(),
        pMirror_,
        gradP_
    );

    if (pressureGradientScheme::debug && res.pSymmetric > 0)
    {
        reportSymmetricPressure(res.pSymmetric, nl, r0, particles);
    }

    scalar Umax = 0;
    scalar accMax = 0;

    // Eqs. (7), (9)
    #pragma omp parallel for schedule(static) reduction(max:Umax, accMax)
    for (label i = 0; i < n; ++i)
    {
        U[i] += dt*(g_ - gradP_[i]);
        r[i] = r0[i] + 0.5*dt*(U0[i] + U[i]);
        isph::makePlanar(r[i]);
        isph::makePlanar(U[i]);
        Umax = std::max(Umax, mag(U[i]));
        accMax = std::max(accMax, mag(U[i] - U0[i])/dt);
    }

    res.Umax = Umax;
    res.accMax = accMax;

    return res;
}


// ************************************************************************* //
