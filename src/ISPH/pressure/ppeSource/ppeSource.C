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

#include "ppeSource.H"
#include "sphOperators.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ppeSource::ppeSource
(
    const dictionary& schemes,
    const SPHKernel& kernel,
    const scalar d0,
    const scalar V
)
:
    densityRelaxation_
    (
        schemes.getCheckOrDefault<scalar>
        (
            "densityRelaxation",
            0.02,
            scalarMinMax(0, 1)
        )
    ),
    densityRelaxationSymmetry_
    (
        schemes.getCheckOrDefault<scalar>
        (
            "densityRelaxationSymmetry",
            0.02,
            scalarMinMax(0, 1)
        )
    ),
    numberDensity0_(latticeNumberDensity(kernel, d0, V))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::ppeSource::latticeNumberDensity
(
    const SPHKernel& kernel,
    const scalar d0,
    const scalar V
)
{
    const label nMax = label(kernel.support()/d0) + 1;
    scalar sum = 0;
    for (label k = -nMax; k <= nMax; ++k)
    {
        for (label i = -nMax; i <= nMax; ++i)
        {
            sum += kernel.W(d0*std::sqrt(scalar(i*i + k*k)));
        }
    }
    return sum*V;
}


void Foam::ppeSource::compute
(
    const scalar dt,
    const scalar V,
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const UList<vector>& U,
    const labelUList& surface,
    const freeSurfaceDetector& detector,
    scalarField& divU
) const
{
    // Eq. (13)
    isph::divergence(nl, V, U, mirrors.Uslip(), divU);

    if (densityRelaxation_ <= 0)
    {
        return;
    }

    const scalarField& nd = detector.numberDensityAll();
    const vectorField& sym = detector.symmetryVector();
    const scalar coeff = densityRelaxation_/(numberDensity0_*dt);
    const label n = nl.nFluid();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (!surface[i] && mag(sym[i]) < densityRelaxationSymmetry_)
        {
            divU[i] += coeff*(numberDensity0_ - nd[i]);
        }
    }
}


// ************************************************************************* //
