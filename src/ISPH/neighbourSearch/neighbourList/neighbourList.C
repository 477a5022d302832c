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
#include <chrono>
#include <type_traits>
#include "sizeWithHeadroom.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourList::neighbourList()
:
    nFluid_(0),
    mirrorWeight_(nullptr),
    nBuilds_(0),
    fillSeconds_{0, 0}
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

    // Visit the candidates of i: f(j, r2, keep), keep for a neighbour: a
    // fluid particle or a mirror, other than i, strictly within the
    // support; a mirror only when i sees the images of its wall element.
    // The distances come from the x-z positions of the build (y = 0: the
    // same r2, to the bit, as from the 3D positions).  With a branch
    // (branch: std::true_type; std::false_type for none) f is
    // called for the neighbours only (keep true).
    const vector2D* pos = position_.cdata();
    const label nFluid = nFluid_;
    auto visit = [&](const label i, auto branch, auto&& f)
    {
        constexpr bool withBranch = decltype(branch)::value;
        const vector2D ri = pos[i];
        cells.forEachNear
        (
            rFluid[i],
            [&](const label j)
            {
                const scalar dx = ri.x() - pos[j].x();
                const scalar dz = ri.y() - pos[j].y();
                const scalar r2 = dx*dx + dz*dz;
                bool keep = (r2 < support2) & (j != i);
                if (withBranch && !keep) return;
                if (j >= nFluid && keep)
                {
                    keep = mirrorParticles::visible
                    (
                        walls, element[j - nFluid], rFluid[i]
                    );
                    if (withBranch && !keep) return;
                }
                f(j, r2, keep);
            }
        );
    };

    // Both passes one way or the other: the faster when last timed
    // (the first build, which touches the lists' memory first, is not
    // timed; the second and third try the two ways)
    const bool faster = fillSeconds_[1] < fillSeconds_[0];
    const bool branchless =
        (nBuilds_ < 3) ? (nBuilds_ == 2)
      : ((nBuilds_ % 32 == 31) ? !faster : faster);
    const bool timed = nBuilds_ > 0;
    ++nBuilds_;
    const auto start = std::chrono::steady_clock::now();

    // Pass 1: the neighbours of each row
    offset_.setSize(nFluid + 1);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid; ++i)
    {
        label n = 0;
        auto count = [&n](const label, const scalar, const bool keep)
        {
            n += keep;
        };
        if (branchless)
        {
            visit(i, std::false_type(), count);
        }
        else
        {
            visit(i, std::true_type(), count);
        }
        offset_[i + 1] = n;
    }
    offset_[0] = 0;
    for (label i = 0; i < nFluid; ++i)
    {
        offset_[i + 1] += offset_[i];
    }
    const label nPairs = offset_[nFluid];
    sizeWithHeadroom(j_, nPairs);
    sizeWithHeadroom(W_, nPairs);
    sizeWithHeadroom(dWdrByR_, nPairs);

    // Pass 2: the pairs' j, and r2 parked in dWdrByR_ until the kernel
    // pass.  Without the branch every candidate is written at the row's
    // cursor, which only a neighbour advances, so a rejected candidate may
    // land on the slot after the row, offset[i + 1].  The rows are shared
    // out in contiguous ranges [lo, hi); where that slot lies before
    // offset[hi] a later row of the same range writes it, else (the
    // range's last rows, and those followed by empty rows only) the row
    // takes the branch.
    label* pairJ = j_.data();
    scalar* pairR2 = dWdrByR_.data();
    const label* offset = offset_.cdata();
    #pragma omp parallel
    {
        const label nThreads = omp_get_num_threads();
        const label t = omp_get_thread_num();
        const label lo = label((long(nFluid)*t)/nThreads);
        const label hi = label((long(nFluid)*(t + 1))/nThreads);
        const label qEnd = offset[hi];
        for (label i = lo; i < hi; ++i)
        {
            label q = offset[i];
            auto store = [&](const label j, const scalar r2, const bool keep)
            {
                pairJ[q] = j;
                pairR2[q] = r2;
                q += keep;
            };
            if (branchless && offset[i + 1] < qEnd)
            {
                visit(i, std::false_type(), store);
            }
            else
            {
                visit(i, std::true_type(), store);
            }
        }
    }
    if (timed)
    {
        fillSeconds_[branchless] = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
    }

    // The kernel, once per pair, by chunks of pairs (one virtual call a
    // chunk); a mirror's volume weight scales its kernel value
    constexpr label chunk = 4096;
    const label nChunks = (nPairs + chunk - 1)/chunk;
    #pragma omp parallel for schedule(static)
    for (label c = 0; c < nChunks; ++c)
    {
        const label b = c*chunk;
        const label e = min(b + chunk, nPairs);
        kernel.evaluateSquared
        (
            e - b, dWdrByR_.cdata() + b, W_.data() + b, dWdrByR_.data() + b
        );
        for (label pairI = b; pairI < e; ++pairI)
        {
            const label j = j_[pairI];
            if (j >= nFluid_)
            {
                W_[pairI] = weight[j - nFluid_]*W_[pairI];
            }
        }
    }
}


// ************************************************************************* //
