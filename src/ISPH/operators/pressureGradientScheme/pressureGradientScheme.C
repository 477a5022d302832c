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

#include "pressureGradientScheme.H"
#include "sphOperators.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(pressureGradientScheme, 0);
}

const Foam::Enum<Foam::pressureGradientScheme::schemeType>
Foam::pressureGradientScheme::schemeTypeNames
({
    { schemeType::symmetric, "symmetric" },
    { schemeType::corrected, "corrected" },
    { schemeType::surfaceSymmetric, "surfaceSymmetric" },
    { schemeType::cornerCorrected, "cornerCorrected" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline bool Foam::pressureGradientScheme::corrected
(
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const labelUList& surface,
    const label i
) const
{
    switch (type_)
    {
        case schemeType::symmetric:
            return false;

        case schemeType::corrected:
            return true;

        case schemeType::cornerCorrected:
        {
            // A mirror blended over an obtuse corner in the support: there
            // eq. (12)'s error 2 p_i sum_j V_j grad W_ij grows with the depth
            const label nF = nl.nFluid();
            const UList<scalar>& w = mirrors.weight();
            for (const label pairI : nl.pairs(i))
            {
                const label j = nl.j(pairI);
                if (nl.isMirror(j) && w[j - nF] < 1 - SMALL)
                {
                    return true;
                }
            }
            return false;
        }

        case schemeType::surfaceSymmetric:
        {
            // Eq. (12) in the surface layer: the surface particles and their
            // fluid neighbours
            if (surface[i])
            {
                return false;
            }
            for (const label pairI : nl.pairs(i))
            {
                const label j = nl.j(pairI);
                if (!nl.isMirror(j) && surface[j])
                {
                    return false;
                }
            }
            return true;
        }
    }

    return false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pressureGradientScheme::pressureGradientScheme(const dictionary& schemes)
:
    type_
    (
        schemeTypeNames.getOrDefault
        (
            "pressureGradient",
            schemes,
            schemeType::surfaceSymmetric
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::pressureGradientScheme::compute
(
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const labelUList& surface,
    const scalar m,
    const scalar V,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror,
    UList<vector>& gradP
) const
{
    const label n = nl.nFluid();
    scalar pSymmetric = 0;

    #pragma omp parallel for schedule(static) reduction(max:pSymmetric)
    for (label i = 0; i < n; ++i)
    {
        if (corrected(nl, mirrors, surface, i))
        {
            gradP[i] =
                isph::pressureGradientCorrectedAt(nl, i, V, rho, p, pMirror);
        }
        else
        {
            gradP[i] = isph::pressureGradientAt(nl, i, m, rho, p, pMirror);
            pSymmetric = std::max(pSymmetric, p[i]);
        }
    }

    return pSymmetric;
}


// ************************************************************************* //
