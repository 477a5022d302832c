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
    Foam::buildCompressedRows

Description
    Builds a compressed-row (CSR) table of nRows rows in two passes over the
    rows, so that the entries of every row can be written in parallel and
    still lie in row order.  visitRow(i, f) calls f(args...) once for each
    entry of row i, in a fixed order; then

    - count: offset[i + 1] = the number of calls of f for row i;
    - offsets: offset[0] = 0, offset[i + 1] += offset[i] (serial running
      sum), so row i holds entries offset[i] to offset[i + 1] - 1;
    - resize(offset[nRows]): the caller sizes its entry arrays;
    - fill: visitRow(i, f) again, with f calling store(i, entryI, args...)
      for entryI = offset[i], offset[i] + 1, ...

    Both passes are OpenMP parallel loops over the rows (static schedule),
    so visitRow must give the same entries in the same order each time and
    store may write only entry entryI.  The mirror particles
    (mirrorParticles) are built with it; the neighbour list, whose passes
    may also run without a branch a candidate, has its own two passes.

SourceFiles
    compressedRows.H

\*---------------------------------------------------------------------------*/

#ifndef compressedRows_H
#define compressedRows_H

#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Build the offsets of nRows compressed rows (size nRows + 1) from the
//  entries visitRow(i, f) gives, let resize(nEntries) size the entry
//  arrays, then store(i, entryI, args...) every entry in row order
template<class VisitRow, class Resize, class Store>
void buildCompressedRows
(
    const label nRows,
    DynamicList<label>& offset,
    VisitRow&& visitRow,
    Resize&& resize,
    Store&& store
)
{
    offset.setSize(nRows + 1);

    // Pass 1: count per row
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nRows; ++i)
    {
        label n = 0;
        visitRow(i, [&n](const auto&...){ ++n; });
        offset[i + 1] = n;
    }

    offset[0] = 0;
    for (label i = 0; i < nRows; ++i)
    {
        offset[i + 1] += offset[i];
    }

    resize(offset[nRows]);

    // Pass 2: fill in row order (deterministic)
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nRows; ++i)
    {
        label entryI = offset[i];
        visitRow
        (
            i,
            [&](const auto&... args)
            {
                store(i, entryI, args...);
                ++entryI;
            }
        );
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
