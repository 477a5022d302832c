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

#include "FickianShifting.H"
#include "planar.H"
#include "MinMax.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleShiftings
{
    defineTypeNameAndDebug(Fickian, 0);
    addToRunTimeSelectionTable(particleShifting, Fickian, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleShiftings::Fickian::Fickian(const dictionary& dict)
:
    A_(dict.getCheckOrDefault<scalar>("A", 6, scalarMinMax(0, 10))),
    maxShift_
    (
        dict.getCheckOrDefault<scalar>("maxShift", 0.2, scalarMinMax(0, 1))
    ),
    maxApplied_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleShiftings::Fickian::shift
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
)
{
    const label n = nl.nFluid();
    const scalar maxDr = maxShift_*d0;
    scalar maxApplied = 0;

    #pragma omp parallel for schedule(static) reduction(max:maxApplied)
    for (label i = 0; i < n; ++i)
    {
        // grad C, and the surface normal the free-surface neighbours see
        vector gradC(Zero);
        vector nSurface(Zero);
        for (const label pairI : nl.pairs(i))
        {
            gradC += nl.gradW(i, pairI);

            const label j = nl.j(pairI);
            if (!nl.isMirror(j) && freeSurface[j])
            {
                const scalar magSj = mag(symmetryVector[j]);
                if (magSj > VSMALL)
                {
                    nSurface += (nl.W(pairI)/magSj)*symmetryVector[j];
                }
            }
        }
        gradC *= V;

        vector dr = -(A_*h*mag(U[i])*dt)*gradC;

        const vector& s = symmetryVector[i];
        const scalar magS = mag(s);
        const scalar magN = mag(nSurface);
        if (magS >= symmetryThreshold)
        {
            const vector nHat = s/magS;
            dr -= (dr & nHat)*nHat;
        }
        else if (magN > VSMALL)
        {
            const vector nHat = nSurface/magN;
            dr -= (dr & nHat)*nHat;
        }
        isph::makePlanar(dr);

        const scalar magDr = mag(dr);
        if (magDr > maxDr)
        {
            dr *= maxDr/magDr;
        }

        r[i] += dr;
        maxApplied = std::max(maxApplied, min(magDr, maxDr)/d0);
    }

    maxApplied_ = maxApplied;
}


// ************************************************************************* //
