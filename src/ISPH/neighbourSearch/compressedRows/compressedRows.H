/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Function
    Foam::buildCompressedRows

Description
    Builds a compressed-row (CSR) table of nRows rows in two passes over the
    rows, so that the entries of every row can be written in parallel and
    still lie in row order:

    - count: offset[i + 1] = count(i), the number of entries of row i;
    - offsets: offset[0] = 0, offset[i + 1] += offset[i] (serial running
      sum), so row i holds entries offset[i] to offset[i + 1];
    - resize(offset[nRows]): the caller sizes its entry arrays;
    - fill: fill(i, offset[i]) writes the entries of row i from index
      offset[i] on, exactly count(i) of them.

    count and fill are called once per row, from an OpenMP parallel loop
    (static schedule); they must visit the same entries of a row in the
    same order.  The neighbour list (neighbourList) and the mirror
    particles (mirrorParticles) are built with it.

SourceFiles
    compressedRows.H

\*---------------------------------------------------------------------------*/

#ifndef compressedRows_H
#define compressedRows_H

#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Build the offsets of nRows compressed rows (size nRows + 1) from
//  count(i), let resize(nEntries) size the entry arrays, then call
//  fill(i, offset[i]) for every row
template<class CountRow, class Resize, class FillRow>
void buildCompressedRows
(
    const label nRows,
    DynamicList<label>& offset,
    CountRow&& count,
    Resize&& resize,
    FillRow&& fill
)
{
    offset.setSize(nRows + 1);

    // Pass 1: count per row
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nRows; ++i)
    {
        offset[i + 1] = count(i);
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
        fill(i, offset[i]);
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
