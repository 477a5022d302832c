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

#include "freeSurfaceDetector.H"
#include "sphOperators.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::freeSurfaceDetector::measureType>
Foam::freeSurfaceDetector::measureTypeNames
({
    { measureType::vectorNorm, "vector" },
    { measureType::printed, "printed" },
});


const Foam::Enum<Foam::freeSurfaceDetector::surfacePressureType>
Foam::freeSurfaceDetector::surfacePressureTypeNames
({
    { surfacePressureType::zero, "zero" },
    { surfacePressureType::halfSpacing, "halfSpacing" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceDetector::freeSurfaceDetector
(
    const dictionary& dict,
    const scalar supportByD0
)
:
    numberDensityThreshold_
    (
        dict.getCheckOrDefault<scalar>
        (
            "numberDensityThreshold",
            0.9,
            scalarMinMax(0, 1)
        )
    ),
    symmetryThreshold_
    (
        dict.getCheckOrDefault<scalar>
        (
            "symmetryThreshold",
            0.1,
            scalarMinMax::ge(0)
        )
    ),
    measure_
    (
        measureTypeNames.getOrDefault
        (
            "symmetryMeasure",
            dict,
            measureType::vectorNorm
        )
    ),
    surfacePressure_
    (
        surfacePressureTypeNames.getOrDefault
        (
            "surfacePressure",
            dict,
            surfacePressureType::halfSpacing
        )
    ),
    sparseThreshold_
    (
        dict.getCheckOrDefault<scalar>
        (
            "sparseThreshold",
            0.5*numberDensityThreshold_,
            scalarMinMax(0, 1)
        )
    ),
    isolatedThreshold_
    (
        dict.getCheckOrDefault<scalar>
        (
            "isolatedThreshold",
            0.35,
            scalarMinMax(0, 1)
        )
    ),
    sparseNeighbours_
    (
        dict.getCheckOrDefault<label>
        (
            "sparseNeighbours",
            0,
            labelMinMax::ge(0)
        )
    ),
    sparseFluidFraction_
    (
        dict.getCheckOrDefault<scalar>
        (
            "sparseFluidFraction",
            0.25,
            scalarMinMax(0, 1)
        )
    ),
    nLattice_(0),
    scanRegion_(dict.getOrDefault<bool>("scanRegion", true)),
    scanRadius_
    (
        dict.getCheckOrDefault<scalar>
        (
            "scanRadius",
            1.3,
            scalarMinMax(0.5, 3)
        )
    )
{
    // Sites (i, k) d0 of the lattice with |(i, k)| d0 < support
    const label m = label(supportByD0) + 1;
    for (label i = -m; i <= m; ++i)
    {
        for (label k = -m; k <= m; ++k)
        {
            if (i*i + k*k < sqr(supportByD0))
            {
                ++nLattice_;
            }
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::freeSurfaceDetector::scanRegionEmpty
(
    const neighbourList& nl,
    const label i,
    const vector& n,
    const scalar h
) const
{
    // Tangent in the x-z plane
    const vector t(-n.z(), 0, n.x());
    const scalar r2Max = 2*h*h;

    for (const label pairI : nl.pairs(i))
    {
        // r_j - r_i, and r_j - T with T = r_i + h n
        const vector rji(-nl.rij(i, pairI));
        const vector rjT(rji - h*n);
        if (magSqr(rji) >= r2Max)
        {
            if (magSqr(rjT) < h*h)
            {
                return false;
            }
        }
        else if (mag(t & rjT) + mag(n & rjT) < h)
        {
            return false;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::freeSurfaceDetector::detect
(
    const neighbourList& nl,
    const scalar V,
    const scalar W0,
    const scalar d0,
    const UList<vector>& r,
    labelList& flags
)
{
    const label n = nl.nFluid();

    isph::numberDensity(nl, V, W0, numberDensity_, numberDensityAll_);

    isph::symmetryVector(nl, V, d0, symmetryVector_);

    const bool printed = (measure_ == measureType::printed);
    if (printed)
    {
        isph::symmetryMeasurePrinted(nl, V, d0, symmetry_);
    }

    flags.setSize(n);
    label nSurface = 0;
    const scalar minFluid = sparseFluidFraction_*nLattice_;

    #pragma omp parallel for schedule(static) reduction(+:nSurface)
    for (label i = 0; i < n; ++i)
    {
        // Eqs. (17) and (18), then the sparse tests: a particle whose
        // number density with its mirrors is below sparseThreshold (a lone
        // splash particle, whose empty neighbourhood is trivially
        // symmetric) is on the surface, and so is one with fewer than
        // sparseNeighbours particles (fluid and mirror, itself included;
        // the pairs exclude i) in its support
        const bool asymmetric =
            (printed ? symmetry_[i] : mag(symmetryVector_[i]))
         >= symmetryThreshold_;
        bool surface =
            (asymmetric && numberDensity_[i] < numberDensityThreshold_)
         || numberDensityAll_[i] < sparseThreshold_
         || 1 + nl.nNeighbours(i) < sparseNeighbours_;

        // Fluid neighbours of i (i excluded), counted once when a test
        // below asks for them
        label nFluidPairs = -1;
        auto fluidPairs = [&]()
        {
            if (nFluidPairs < 0)
            {
                nFluidPairs = 0;
                for (const label pairI : nl.pairs(i))
                {
                    nFluidPairs += !nl.isMirror(nl.j(pairI));
                }
            }
            return nFluidPairs;
        };

        // With the scan region on, an asymmetric particle away from the
        // walls (no mirror in its support) is a candidate whatever its
        // number density: the top row of a crest whose particles have
        // clumped has the number density of the interior, and only the
        // scan region, empty above it, tells it from an inner particle.
        // Next to a wall the number density decides: where the mirrors
        // are incomplete (a corner, a telescopic piece that has shrunk)
        // the scan region looks empty although the wall fills it
        if (!surface && asymmetric && scanRegion_)
        {
            surface = (fluidPairs() == nl.nNeighbours(i));
        }

        // Alone, or nearly (a droplet on a wall), or too few fluid
        // particles in the support for a PPE row (spray): surface
        // whatever its mirrors, and not for the scan region to overrule
        const bool isolated =
            numberDensity_[i] < isolatedThreshold_
         || (minFluid > 0 && 1 + fluidPairs() < minFluid);

        bool confirmed = surface || isolated;
        if (surface && !isolated && scanRegion_)
        {
            const vector& s = symmetryVector_[i];
            const scalar magS = mag(s);
            confirmed =
                magS < VSMALL
             || scanRegionEmpty(nl, i, s/magS, scanRadius_*d0);
        }

        flags[i] = isolated ? label(sparse) : label(confirmed ? 1 : 0);
        nSurface += (flags[i] != 0);
    }

    nSurface += flagIsolated(nl, r, flags);

    return nSurface;
}


Foam::label Foam::freeSurfaceDetector::flagIsolated
(
    const neighbourList& nl,
    const UList<vector>& r,
    labelList& flags
)
{
    const label n = nl.nFluid();
    parent_.setSize(n);
    forAll(parent_, i)
    {
        parent_[i] = i;
    }

    auto root = [this](label i)
    {
        while (parent_[i] != i)
        {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    };

    for (label i = 0; i < n; ++i)
    {
        for (const label pairI : nl.pairs(i))
        {
            const label j = nl.j(pairI);
            if (nl.isMirror(j) || j < i) continue;
            const label a = root(i), b = root(j);
            if (a != b)
            {
                parent_[max(a, b)] = min(a, b);
            }
        }
    }

    setSurface_.setSize(n);
    setSize_.setSize(n);
    setTop_.setSize(n);
    setSurface_ = 0;
    setSize_ = 0;
    setTop_ = -1;
    for (label i = 0; i < n; ++i)
    {
        const label a = root(i);
        setSurface_[a] += flags[i];
        ++setSize_[a];
        if (setTop_[a] < 0 || r[i].z() > r[setTop_[a]].z())
        {
            setTop_[a] = i;
        }
    }

    label nFlagged = 0;
    for (label i = 0; i < n; ++i)
    {
        const label a = root(i);
        if (setSurface_[a] == 0 && (setSize_[a] <= 50 || setTop_[a] == i))
        {
            flags[i] = 1;
            ++nFlagged;
        }
    }
    return nFlagged;
}


void Foam::freeSurfaceDetector::surfacePressure
(
    const labelUList& flags,
    const vector& g,
    const scalar rho,
    const scalar d0,
    scalarField& pSurface
) const
{
    const label n = flags.size();
    pSurface.setSize(n);

    if (surfacePressure_ == surfacePressureType::zero)
    {
        pSurface = 0;
        return;
    }

    const scalar coeff = 0.5*rho*d0;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar ps = 0;
        if (flags[i])
        {
            const vector& s = symmetryVector_[i];
            const scalar magS = mag(s);
            if (magS > VSMALL)
            {
                ps = coeff*max(0, -(g & s)/magS);
            }
        }
        pSurface[i] = ps;
    }
}


// ************************************************************************* //
