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

#include "aggregationHierarchy.H"

#include <omp.h>
#include <cmath>
#include "sizeWithHeadroom.H"
#include "fixedOrderSum.H"

// * * * * * * * * * * * * * * * * Constructor  * * * * * * * * * * * * * * //

Foam::aggregationHierarchy::aggregationHierarchy(const controls& c)
:
    controls_(c),
    levels_(c.maxLevels),
    nLevels_(0),
    direct_(true),
    lu_(),
    pivot_(),
    marker_(omp_get_max_threads())
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::aggregationHierarchy::aggregate(const label l)
{
    level& L = levels_[l];
    const label n = L.n;
    const label* outer = L.outer;
    const label* inner = L.inner;
    const float* values = L.values;
    const label nBlocks = L.blockStart.size() - 1;
    const label extra = controls_.aggregateSize - 1;
    const scalar theta = controls_.strongThreshold;
    const bool par = parallel(n);

    sizeWithHeadroom(L.agg, n);
    // Size of each aggregate, indexed by the block's first row + local id
    // (a block has at most as many aggregates as rows)
    sizeWithHeadroom(L.memberStart, n + 1);
    DynamicList<label>& nAgg = L.aggBlockStart;
    nAgg.setSize(nBlocks + 1);
    nAgg = 0;

    #pragma omp parallel for schedule(static, 1) if(par)
    for (label blk = 0; blk < nBlocks; ++blk)
    {
        const label s = L.blockStart[blk];
        const label e = L.blockStart[blk + 1];
        label* agg = L.agg.data();
        label* size = L.memberStart.data() + s;

        for (label i = s; i < e; ++i)
        {
            agg[i] = -1;
        }

        label nc = 0;
        for (label i = s; i < e; ++i)
        {
            if (agg[i] >= 0) continue;

            scalar maxNeg = 0;
            for (label q = outer[i]; q < outer[i + 1]; ++q)
            {
                if (inner[q] != i) maxNeg = max(maxNeg, -values[q]);
            }
            const scalar strong = theta*maxNeg;

            // The strongest strong neighbour of i in the block, aggregated
            // or not as asked; -1 if none
            auto strongest = [&](const bool aggregated)
            {
                label best = -1;
                scalar bestVal = 0;
                for (label q = outer[i]; q < outer[i + 1]; ++q)
                {
                    const label j = inner[q];
                    if
                    (
                        j != i && j >= s && j < e
                     && (agg[j] >= 0) == aggregated
                     && -values[q] >= strong && -values[q] > bestVal
                    )
                    {
                        best = j;
                        bestVal = -values[q];
                    }
                }
                return best;
            };

            // Take the strongest unaggregated neighbours in the block
            const label id = nc;
            label taken = 0;
            for (label t = 0; t < extra && maxNeg > 0; ++t)
            {
                const label best = strongest(false);
                if (best < 0) break;
                agg[best] = id;
                ++taken;
            }

            if (taken == 0 && maxNeg > 0)
            {
                // Join the aggregate of the strongest neighbour in the block
                const label best = strongest(true);
                if (best >= 0)
                {
                    agg[i] = agg[best];
                    ++size[agg[i]];
                    continue;
                }
            }

            agg[i] = id;
            size[id] = taken + 1;
            ++nc;
        }
        nAgg[blk + 1] = nc;
    }

    // Number the aggregates block after block
    for (label blk = 0; blk < nBlocks; ++blk)
    {
        nAgg[blk + 1] += nAgg[blk];
    }
    const label nc = nAgg[nBlocks];

    // Member lists: sizes to offsets (sizes sit at each block's first row)
    DynamicList<label>& start = L.memberStart;
    {
        // gather the sizes to the global numbering first (in place is
        // safe: aggregate nAgg[blk] + k <= blockStart[blk] + k)
        for (label blk = 0; blk < nBlocks; ++blk)
        {
            const label s = L.blockStart[blk];
            const label nb = nAgg[blk + 1] - nAgg[blk];
            for (label k = 0; k < nb; ++k)
            {
                start[nAgg[blk] + k] = start[s + k];
            }
        }
        label sum = 0;
        for (label I = 0; I < nc; ++I)
        {
            const label sz = start[I];
            start[I] = sum;
            sum += sz;
        }
        start[nc] = sum;
    }
    sizeWithHeadroom(L.members, n);

    #pragma omp parallel for schedule(static, 1) if(par)
    for (label blk = 0; blk < nBlocks; ++blk)
    {
        const label s = L.blockStart[blk];
        const label e = L.blockStart[blk + 1];
        const label off = nAgg[blk];
        label* agg = L.agg.data();
        for (label i = s; i < e; ++i)
        {
            agg[i] += off;
        }
        // start[I] is the cursor of aggregate I while the rows are filed
        for (label i = s; i < e; ++i)
        {
            L.members[start[agg[i]]++] = i;
        }
    }
    // the cursors advanced each start to the next one's: shift back
    for (label I = nc; I > 0; --I)
    {
        start[I] = start[I - 1];
    }
    start[0] = 0;

    return nc;
}


void Foam::aggregationHierarchy::galerkin(const label l, const label nc)
{
    level& F = levels_[l];
    level& C = levels_[l + 1];
    C.n = nc;
    sizeWithHeadroom(C.outerStore, nc + 1);

    const label* fOuter = F.outer;
    const label* fInner = F.inner;
    const float* fValues = F.values;
    const label* agg = F.agg.cdata();
    const label* start = F.memberStart.cdata();
    const label* members = F.members.cdata();

    for (auto& m : marker_)
    {
        sizeWithHeadroom(m, nc);
    }
    const bool par = parallel(F.n);

    // Pass 1: distinct columns of each coarse row
    #pragma omp parallel if(par)
    {
        label* mark = marker_[omp_get_thread_num()].data();
        for (label I = 0; I < nc; ++I)
        {
            mark[I] = -1;
        }
        #pragma omp for schedule(static)
        for (label I = 0; I < nc; ++I)
        {
            label len = 0;
            for (label m = start[I]; m < start[I + 1]; ++m)
            {
                const label i = members[m];
                for (label q = fOuter[i]; q < fOuter[i + 1]; ++q)
                {
                    const label J = agg[fInner[q]];
                    if (mark[J] != I)
                    {
                        mark[J] = I;
                        ++len;
                    }
                }
            }
            C.outerStore[I + 1] = len;
        }
    }

    C.outerStore[0] = 0;
    for (label I = 0; I < nc; ++I)
    {
        C.outerStore[I + 1] += C.outerStore[I];
    }
    const label nnz = C.outerStore[nc];
    sizeWithHeadroom(C.innerStore, nnz);
    sizeWithHeadroom(C.valuesStore, nnz);

    // Pass 2: sums (mark holds the position of column J in row I)
    #pragma omp parallel if(par)
    {
        label* pos = marker_[omp_get_thread_num()].data();
        for (label I = 0; I < nc; ++I)
        {
            pos[I] = -1;
        }
        #pragma omp for schedule(static)
        for (label I = 0; I < nc; ++I)
        {
            const label begin = C.outerStore[I];
            label end = begin;
            for (label m = start[I]; m < start[I + 1]; ++m)
            {
                const label i = members[m];
                for (label q = fOuter[i]; q < fOuter[i + 1]; ++q)
                {
                    const label J = agg[fInner[q]];
                    const label p = pos[J];
                    if (p >= begin && p < end && C.innerStore[p] == J)
                    {
                        C.valuesStore[p] += fValues[q];
                    }
                    else
                    {
                        pos[J] = end;
                        C.innerStore[end] = J;
                        C.valuesStore[end] = fValues[q];
                        ++end;
                    }
                }
            }

            // Sort the columns (the forward sweep from zero stops at the
            // diagonal)
            label* cols = C.innerStore.data();
            scalar* vals = C.valuesStore.data();
            for (label a = begin + 1; a < end; ++a)
            {
                const label cj = cols[a];
                const scalar vj = vals[a];
                label b = a;
                for (; b > begin && cols[b - 1] > cj; --b)
                {
                    cols[b] = cols[b - 1];
                    vals[b] = vals[b - 1];
                }
                cols[b] = cj;
                vals[b] = vj;
            }
        }
    }

    sizeWithHeadroom(C.valuesF, nnz);
    #pragma omp parallel for schedule(static) if(par)
    for (label q = 0; q < nnz; ++q)
    {
        C.valuesF[q] = float(C.valuesStore[q]);
    }

    C.outer = C.outerStore.cdata();
    C.inner = C.innerStore.cdata();
    C.values = C.valuesF.cdata();
}


void Foam::aggregationHierarchy::smootherData(const label l)
{
    level& L = levels_[l];
    const label n = L.n;
    const label nBlocks = L.blockStart.size() - 1;
    const bool par = parallel(n);

    sizeWithHeadroom(L.invL1Diag, n);
    sizeWithHeadroom(L.qIn, n);
    sizeWithHeadroom(L.qDiag, n);
    sizeWithHeadroom(L.qOut, n);
    sizeWithHeadroom(L.snapshot, n);
    if (l > 0)
    {
        sizeWithHeadroom(L.b, n);
        sizeWithHeadroom(L.x, n);
        if (controls_.kCycle)
        {
            for (auto* f : {&L.v1, &L.v2, &L.w1, &L.w2, &L.r2})
            {
                sizeWithHeadroom(*f, n);
            }
        }
    }

    #pragma omp parallel for schedule(static, 1) if(par)
    for (label blk = 0; blk < nBlocks; ++blk)
    {
        const label s = L.blockStart[blk];
        const label e = L.blockStart[blk + 1];
        for (label i = s; i < e; ++i)
        {
            scalar d = 0;
            for (label q = L.outer[i]; q < L.outer[i + 1]; ++q)
            {
                const label j = L.inner[q];
                if (j == i)
                {
                    d += L.values[q];
                }
                else if (j < s || j >= e)
                {
                    d += mag(L.values[q]);
                }
            }
            L.invL1Diag[i] = (d != 0) ? 1/d : 0;

            label q = L.outer[i];
            const label end = L.outer[i + 1];
            for (; q < end && L.inner[q] < s; ++q) {}
            L.qIn[i] = q;
            for (; q < end && L.inner[q] < i; ++q) {}
            L.qDiag[i] = q;
            for (; q < end && L.inner[q] < e; ++q) {}
            L.qOut[i] = q;
        }
    }
}


void Foam::aggregationHierarchy::factorCoarsest()
{
    const level& L = levels_[nLevels_ - 1];
    const label n = L.n;
    lu_.setSize(n*n);
    pivot_.setSize(n);
    lu_ = 0;
    for (label i = 0; i < n; ++i)
    {
        for (label q = L.outer[i]; q < L.outer[i + 1]; ++q)
        {
            lu_[i*n + L.inner[q]] += L.values[q];
        }
    }

    // Doolittle with partial pivoting: PA = LU in place
    for (label k = 0; k < n; ++k)
    {
        label p = k;
        scalar big = mag(lu_[k*n + k]);
        for (label i = k + 1; i < n; ++i)
        {
            if (mag(lu_[i*n + k]) > big)
            {
                big = mag(lu_[i*n + k]);
                p = i;
            }
        }
        pivot_[k] = p;
        if (p != k)
        {
            for (label j = 0; j < n; ++j)
            {
                std::swap(lu_[k*n + j], lu_[p*n + j]);
            }
        }
        const scalar piv = lu_[k*n + k];
        if (piv == 0) continue;   // singular: that unknown is left at zero
        for (label i = k + 1; i < n; ++i)
        {
            const scalar f = (lu_[i*n + k] /= piv);
            if (f == 0) continue;
            scalar* ri = lu_.data() + i*n;
            const scalar* rk = lu_.cdata() + k*n;
            for (label j = k + 1; j < n; ++j)
            {
                ri[j] -= f*rk[j];
            }
        }
    }
}


void Foam::aggregationHierarchy::solveCoarsest
(
    const scalar* b,
    scalar* x
) const
{
    const label n = levels_[nLevels_ - 1].n;
    for (label i = 0; i < n; ++i)
    {
        x[i] = b[i];
    }
    for (label k = 0; k < n; ++k)
    {
        std::swap(x[k], x[pivot_[k]]);
    }
    for (label i = 0; i < n; ++i)
    {
        scalar s = x[i];
        const scalar* ri = lu_.cdata() + i*n;
        for (label j = 0; j < i; ++j)
        {
            s -= ri[j]*x[j];
        }
        x[i] = s;
    }
    for (label i = n - 1; i >= 0; --i)
    {
        scalar s = x[i];
        const scalar* ri = lu_.cdata() + i*n;
        for (label j = i + 1; j < n; ++j)
        {
            s -= ri[j]*x[j];
        }
        x[i] = (ri[i] != 0) ? s/ri[i] : 0;
    }
}


void Foam::aggregationHierarchy::sweep
(
    const label l,
    const scalar* b,
    scalar* x,
    const bool backward,
    const bool fromZero
)
{
    level& L = levels_[l];
    const label n = L.n;
    const label nBlocks = L.blockStart.size() - 1;
    scalar* snap = L.snapshot.data();
    const bool par = parallel(n);

    if (fromZero)
    {
        #pragma omp parallel for schedule(static) if(par)
        for (label i = 0; i < n; ++i)
        {
            x[i] = 0;
        }
    }
    else if (nBlocks > 1)
    {
        #pragma omp parallel for schedule(static) if(par)
        for (label i = 0; i < n; ++i)
        {
            snap[i] = x[i];
        }
    }

    const label* outer = L.outer;
    const label* inner = L.inner;
    const float* values = L.values;
    const scalar* invD = L.invL1Diag.cdata();
    const label* qIn = L.qIn.cdata();
    const label* qDiag = L.qDiag.cdata();
    const label* qOut = L.qOut.cdata();

    // Each row's columns in their order: those below the block (the
    // values before the sweep), in it (the newest), above it (before)
    #pragma omp parallel for schedule(static, 1) if(par)
    for (label blk = 0; blk < nBlocks; ++blk)
    {
        const label s = L.blockStart[blk];
        const label e = L.blockStart[blk + 1];

        if (fromZero && !backward)
        {
            // x is zero from row i on and outside the block: only the
            // columns s <= j < i count
            for (label i = s; i < e; ++i)
            {
                scalar r = b[i];
                for (label q = qIn[i]; q < qDiag[i]; ++q)
                {
                    r -= values[q]*x[inner[q]];
                }
                x[i] = r*invD[i];
            }
            continue;
        }

        auto relax = [&](const label i)
        {
            scalar r = b[i];
            label q = outer[i];
            if (!fromZero)
            {
                for (; q < qIn[i]; ++q)
                {
                    r -= values[q]*snap[inner[q]];
                }
            }
            for (q = qIn[i]; q < qOut[i]; ++q)
            {
                r -= values[q]*x[inner[q]];
            }
            if (!fromZero)
            {
                for (; q < outer[i + 1]; ++q)
                {
                    r -= values[q]*snap[inner[q]];
                }
            }
            x[i] += r*invD[i];
        };

        if (backward)
        {
            for (label i = e - 1; i >= s; --i) relax(i);
        }
        else
        {
            for (label i = s; i < e; ++i) relax(i);
        }
    }
}


void Foam::aggregationHierarchy::cycle
(
    const label l,
    const scalar* b,
    scalar* x
)
{
    if (l == nLevels_ - 1)
    {
        if (direct_)
        {
            solveCoarsest(b, x);
        }
        else
        {
            // coarsening stalled above nCoarsest rows: smooth there
            for (label s = 0; s < 2; ++s)
            {
                sweep(l, b, x, false, s == 0);
                sweep(l, b, x, true, false);
            }
        }
        return;
    }

    level& F = levels_[l];
    level& C = levels_[l + 1];
    const label n = F.n;
    const bool par = parallel(n);

    for (label s = 0; s < controls_.nPreSweeps; ++s)
    {
        sweep(l, b, x, false, s == 0);
    }
    if (controls_.nPreSweeps == 0)
    {
        #pragma omp parallel for schedule(static) if(par)
        for (label i = 0; i < n; ++i)
        {
            x[i] = 0;
        }
    }

    // Residual, restricted to the aggregates (an aggregate lies in one
    // block: a block's rows sum into its own aggregates)
    scalar* bc = C.b.data();
    const label nBlocks = F.blockStart.size() - 1;
    #pragma omp parallel for schedule(static, 1) if(par)
    for (label blk = 0; blk < nBlocks; ++blk)
    {
        for (label I = F.aggBlockStart[blk]; I < F.aggBlockStart[blk + 1]; ++I)
        {
            bc[I] = 0;
        }
        for (label i = F.blockStart[blk]; i < F.blockStart[blk + 1]; ++i)
        {
            scalar r = b[i];
            for (label q = F.outer[i]; q < F.outer[i + 1]; ++q)
            {
                r -= F.values[q]*x[F.inner[q]];
            }
            bc[F.agg[i]] += r;
        }
    }

    coarseCorrection(l + 1, bc, C.x.data());

    const scalar* xc = C.x.cdata();
    const label* agg = F.agg.cdata();
    const scalar alpha = controls_.overCorrection;
    #pragma omp parallel for schedule(static) if(par)
    for (label i = 0; i < n; ++i)
    {
        x[i] += alpha*xc[agg[i]];
    }

    for (label s = 0; s < controls_.nPostSweeps; ++s)
    {
        sweep(l, b, x, true, false);
    }
}


void Foam::aggregationHierarchy::multiply
(
    const label l,
    const scalar* u,
    scalar* y
) const
{
    const level& L = levels_[l];
    const bool par = parallel(L.n);
    #pragma omp parallel for schedule(static) if(par)
    for (label i = 0; i < L.n; ++i)
    {
        scalar s = 0;
        for (label q = L.outer[i]; q < L.outer[i + 1]; ++q)
        {
            s += L.values[q]*u[L.inner[q]];
        }
        y[i] = s;
    }
}


void Foam::aggregationHierarchy::coarseCorrection
(
    const label c,
    const scalar* b,
    scalar* x
)
{
    if
    (
        !controls_.kCycle
     || c == nLevels_ - 1
     || (c > 1 && levels_[c].n < controls_.kCycleMinRows)
    )
    {
        cycle(c, b, x);
        return;
    }

    // K-cycle: two steps of GCR on level c, each preconditioned by a cycle
    level& L = levels_[c];
    const label n = L.n;
    const bool par = parallel(n);
    auto dot = [par, n](const scalar* a, const scalar* b)
    {
        return fixedOrderDot(n, a, b, par);
    };
    scalar* v1 = L.v1.data();
    scalar* v2 = L.v2.data();
    scalar* w1 = L.w1.data();
    scalar* w2 = L.w2.data();
    scalar* r2 = L.r2.data();

    cycle(c, b, v1);
    multiply(c, v1, w1);
    // w1.w1 and w1.b in one pass (each sum as fixedOrderDot would make it)
    scalar wwWb[2];
    fixedOrderSums<2>
    (
        n,
        [=](const label i, scalar* a)
        {
            a[0] += w1[i]*w1[i];
            a[1] += w1[i]*b[i];
        },
        wwWb,
        par
    );
    const scalar rho1 = wwWb[0];
    if (rho1 <= 0)
    {
        for (label i = 0; i < n; ++i)
        {
            x[i] = v1[i];
        }
        return;
    }
    const scalar alpha1 = wwWb[1]/rho1;

    scalar bbRr[2];
    fixedOrderSums<2>
    (
        n,
        [=](const label i, scalar* a)
        {
            r2[i] = b[i] - alpha1*w1[i];
            a[0] += b[i]*b[i];
            a[1] += r2[i]*r2[i];
        },
        bbRr,
        par
    );
    if (bbRr[1] <= sqr(controls_.kCycleTolerance)*bbRr[0])
    {
        #pragma omp parallel for schedule(static) if(par)
        for (label i = 0; i < n; ++i)
        {
            x[i] = alpha1*v1[i];
        }
        return;
    }

    cycle(c, r2, v2);
    multiply(c, v2, w2);
    const scalar beta = dot(w2, w1)/rho1;
    scalar wwWr[2];
    fixedOrderSums<2>
    (
        n,
        [=](const label i, scalar* a)
        {
            w2[i] -= beta*w1[i];
            a[0] += w2[i]*w2[i];
            a[1] += w2[i]*r2[i];
        },
        wwWr,
        par
    );
    const scalar alpha2 = (wwWr[0] > 0) ? wwWr[1]/wwWr[0] : 0;
    #pragma omp parallel for schedule(static) if(par)
    for (label i = 0; i < n; ++i)
    {
        x[i] = (alpha1 - alpha2*beta)*v1[i] + alpha2*v2[i];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::aggregationHierarchy::setup
(
    const label n,
    const label* outer,
    const label* inner,
    const scalar* values
)
{
    const label nThreads = max(label(1), label(omp_get_max_threads()));
    if (marker_.size() < nThreads)
    {
        marker_.setSize(nThreads);
    }
    const label nBlocks = blockCount(n);

    level& F = levels_[0];
    F.n = n;
    F.outer = outer;
    F.inner = inner;
    {
        const label nnz = outer[n];
        const bool par = parallel(n);
        sizeWithHeadroom(F.valuesF, nnz);
        #pragma omp parallel for schedule(static) if(par)
        for (label q = 0; q < nnz; ++q)
        {
            F.valuesF[q] = float(values[q]);
        }
        F.values = F.valuesF.cdata();
    }
    F.blockStart.setSize(nBlocks + 1);
    for (label blk = 0; blk <= nBlocks; ++blk)
    {
        F.blockStart[blk] = label((long(n)*blk)/nBlocks);
    }
    smootherData(0);
    nLevels_ = 1;

    while
    (
        levels_[nLevels_ - 1].n > controls_.nCoarsest
     && nLevels_ < levels_.size()
    )
    {
        const label l = nLevels_ - 1;
        level& L = levels_[l];
        const label nc = aggregate(l);
        if (nc >= L.n || nc == 0)
        {
            break;   // no coarsening: L stays the coarsest level
        }

        galerkin(l, nc);

        // A coarse block holds the aggregates of whole fine blocks
        // (adjacent ones merged where the coarse level has fewer blocks)
        const label nbF = L.aggBlockStart.size() - 1;
        const label nbC = min(nbF, blockCount(nc));
        DynamicList<label>& cStart = levels_[l + 1].blockStart;
        cStart.setSize(nbC + 1);
        for (label blk = 0; blk <= nbC; ++blk)
        {
            cStart[blk] = L.aggBlockStart[(blk*nbF)/nbC];
        }
        smootherData(l + 1);
        ++nLevels_;

        if (scalar(nc) > 0.9*scalar(L.n))
        {
            break;   // coarsening stalls
        }
    }

    direct_ = (levels_[nLevels_ - 1].n <= 2*controls_.nCoarsest);
    if (direct_)
    {
        factorCoarsest();
    }
}


void Foam::aggregationHierarchy::precondition(const scalar* r, scalar* z)
{
    cycle(0, r, z);
}


Foam::scalar Foam::aggregationHierarchy::operatorComplexity() const
{
    scalar nnz = 0;
    for (label l = 0; l < nLevels_; ++l)
    {
        nnz += levels_[l].outer[levels_[l].n];
    }
    const scalar nnz0 = levels_[0].outer[levels_[0].n];
    return (nnz0 > 0) ? nnz/nnz0 : 1;
}


// ************************************************************************* //
