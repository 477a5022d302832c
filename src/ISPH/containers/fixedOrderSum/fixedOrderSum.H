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
-------------------------------------------------------------------------------
Function
    Foam::fixedOrderSum, Foam::fixedOrderSums

Description
    Sums over the rows 0 <= i < n, threaded with OpenMP, whose value does
    not depend on the number of threads.  The rows are cut into
    fixedOrderChunks contiguous chunks by the row count alone; each chunk
    is summed in row order, by whichever thread gets it, and the chunk sums
    are added in chunk order:

        S = sum_{c = 0}^{C - 1} ( sum_{i = b_c}^{b_{c+1} - 1} t_i ),
        b_c = floor(n c / C),   C = fixedOrderChunks = 64.

    An OpenMP reduction(+) adds one partial sum per thread, so its last
    bits change with the thread count; in the pressure solve that is
    enough for the particles' paths, and an overtopped volume, to depend
    on the machine's load (the thread governor changes the thread count
    while a run goes on).

    fixedOrderSums adds K sums in one pass: term(i, s) adds row i's terms
    to s[0] .. s[K-1].

SourceFiles
    fixedOrderSum.H

\*---------------------------------------------------------------------------*/

#ifndef fixedOrderSum_H
#define fixedOrderSum_H

#include "label.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Number of chunks of a fixed-order sum
constexpr label fixedOrderChunks = 64;


//- K sums over 0 <= i < n: term(i, s) adds row i's terms to s[0..K-1];
//  threaded when par
template<int K, class Term>
inline void fixedOrderSums
(
    const label n,
    const Term& term,
    scalar (&sums)[K],
    const bool par = true
)
{
    scalar part[fixedOrderChunks][K];

    #pragma omp parallel for schedule(static) if(par)
    for (label c = 0; c < fixedOrderChunks; ++c)
    {
        scalar s[K];
        for (int k = 0; k < K; ++k)
        {
            s[k] = 0;
        }
        const label begin = label((long(n)*c)/fixedOrderChunks);
        const label end = label((long(n)*(c + 1))/fixedOrderChunks);
        for (label i = begin; i < end; ++i)
        {
            term(i, s);
        }
        for (int k = 0; k < K; ++k)
        {
            part[c][k] = s[k];
        }
    }

    for (int k = 0; k < K; ++k)
    {
        sums[k] = 0;
    }
    for (label c = 0; c < fixedOrderChunks; ++c)
    {
        for (int k = 0; k < K; ++k)
        {
            sums[k] += part[c][k];
        }
    }
}


//- The sum over 0 <= i < n of term(i); threaded when par
template<class Term>
inline scalar fixedOrderSum
(
    const label n,
    const Term& term,
    const bool par = true
)
{
    scalar s[1];
    fixedOrderSums<1>
    (
        n,
        [&term](const label i, scalar* a) { a[0] += term(i); },
        s,
        par
    );
    return s[0];
}


//- The dot product sum_i a_i b_i, in a fixed order; threaded when par
inline scalar fixedOrderDot
(
    const label n,
    const scalar* a,
    const scalar* b,
    const bool par = true
)
{
    return fixedOrderSum
    (
        n,
        [a, b](const label i) { return a[i]*b[i]; },
        par
    );
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
