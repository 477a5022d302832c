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
#include <omp.h>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourList::neighbourList()
:
    nFluid_(0),
    mirrorWeight_(nullptr),
    threadPairs_()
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

    // r_i - r_j of a fluid or mirror neighbour j
    auto separation = [&](const vector& ri, const label j)
    {
        return ri - ((j >= nFluid_) ? rMirror[j - nFluid_] : rFluid[j]);
    };

    const label nThreads = omp_get_max_threads();
    if (threadPairs_.size() < nThreads)
    {
        threadPairs_.setSize(nThreads);
    }

    offset_.setSize(nFluid_ + 1);
    offset_[0] = 0;

    #pragma omp parallel
    {
        DynamicList<label>& found = threadPairs_[omp_get_thread_num()];
        found.clear();

        // Search: the neighbours of the rows of this thread, in row order.
        // A neighbour is a fluid particle or a mirror, other than i,
        // strictly within the support; a mirror only when i sees the
        // images of its wall element.
        #pragma omp for schedule(static)
        for (label i = 0; i < nFluid_; ++i)
        {
            const vector& ri = rFluid[i];
            const label n0 = found.size();

            cells.forEachNear
            (
                ri,
                [&](const label j)
                {
                    if (j == i) return;

                    if (magSqr(separation(ri, j)) >= support2) return;

                    if
                    (
                        j >= nFluid_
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

                    found.append(j);
                }
            );

            offset_[i + 1] = found.size() - n0;
        }

        #pragma omp single
        {
            for (label i = 0; i < nFluid_; ++i)
            {
                offset_[i + 1] += offset_[i];
            }
            const label nPairs = offset_[nFluid_];
            j_.setSize(nPairs);
            rij_.setSize(nPairs);
            W_.setSize(nPairs);
            dWdrByR_.setSize(nPairs);
        }

        // Fill: the same static schedule gives this thread the same rows,
        // whose neighbours it found in this order.  The kernel is evaluated
        // once per pair.
        label foundI = 0;
        #pragma omp for schedule(static)
        for (label i = 0; i < nFluid_; ++i)
        {
            const vector& ri = rFluid[i];
            for (label pairI = offset_[i]; pairI < offset_[i + 1]; ++pairI)
            {
                const label j = found[foundI++];
                const vector rij(separation(ri, j));
                const scalar r = std::sqrt(magSqr(rij));
                j_[pairI] = j;
                rij_[pairI] = vector2D(rij.x(), rij.z());
                // A mirror's volume weight scales its kernel values
                const scalar w = (j < nFluid_) ? 1 : weight[j - nFluid_];
                scalar Wr, dWdr;
                kernel.evaluate(r, Wr, dWdr);
                W_[pairI] = w*Wr;
                // as SPHKernel::gradW, (dW/dr/r) r_ij, the weight applied
                // in gradW(pairI)
                dWdrByR_[pairI] = (r > VSMALL) ? dWdr/r : 0;
            }
        }
    }
}


// ************************************************************************* //
