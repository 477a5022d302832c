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

#include "neighbourList.H"
#include "compressedRows.H"
#include "sizeWithHeadroom.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourList::neighbourList()
:
    nFluid_(0),
    mirrorWeight_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::neighbourList::build
(
    const UList<vector>& rFluid,
    const mirrorParticles& mirrors,
    const wallGeometry& walls,
    const SPHKernel& kernel,
    const cellList& cells
)
{
    nFluid_ = rFluid.size();
    const UList<vector>& rMirror = mirrors.position();
    const UList<label>& element = mirrors.element();
    const UList<scalar>& weight = mirrors.weight();
    mirrorWeight_ = &weight;
    const scalar support = kernel.support();
    const scalar support2 = support*support;

    // The positions the pairs' r_ij are formed from
    const label nMirror = rMirror.size();
    sizeWithHeadroom(position_, nFluid_ + nMirror);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_ + nMirror; ++i)
    {
        const vector& r = (i < nFluid_) ? rFluid[i] : rMirror[i - nFluid_];
        position_[i] = vector2D(r.x(), r.z());
    }

    // Visit the neighbours of i: f(j, rij, r2).  A neighbour is a fluid
    // particle or a mirror, other than i, strictly within the support; a
    // mirror only when i sees the images of its wall element.
    auto visit = [&](const label i, auto&& f)
    {
        const vector& ri = rFluid[i];

        cells.forEachNear
        (
            ri,
            [&](const label j)
            {
                if (j == i) return;

                const bool mirror = (j >= nFluid_);
                const vector rij =
                    ri - (mirror ? rMirror[j - nFluid_] : rFluid[j]);
                const scalar r2 = magSqr(rij);

                if (r2 >= support2) return;

                if
                (
                    mirror
                 && !mirrorParticles::visible
                    (
                        walls,
                        element[j - nFluid_],
                        ri
                    )
                )
                {
                    return;
                }

                f(j, rij, r2);
            }
        );
    };

    buildCompressedRows
    (
        nFluid_,
        offset_,
        visit,
        [&](const label nPairs)
        {
            sizeWithHeadroom(j_, nPairs);
            sizeWithHeadroom(W_, nPairs);
            sizeWithHeadroom(dWdrByR_, nPairs);
        },
        // The kernel is evaluated once per pair
        [&]
        (
            const label,
            const label pairI,
            const label j,
            const vector&,
            const scalar r2
        )
        {
            const scalar r = std::sqrt(r2);
            j_[pairI] = j;
            // A mirror's volume weight scales its kernel values
            const scalar w = (j < nFluid_) ? 1 : weight[j - nFluid_];
            scalar Wr, dWdr;
            kernel.evaluate(r, Wr, dWdr);
            W_[pairI] = w*Wr;
            // as SPHKernel::gradW, (dW/dr/r) r_ij, the weight applied in
            // gradW(i, pairI)
            dWdrByR_[pairI] = (r > VSMALL) ? dWdr/r : 0;
        }
    );
}


// ************************************************************************* //
