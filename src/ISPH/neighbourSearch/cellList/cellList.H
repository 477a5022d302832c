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
Class
    Foam::cellList

Description
    Uniform square bins of size cellSize over the x-z bounds of a set of
    points (half a cell of margin on each side), filled by a stable
    counting sort: cellStart(c) to cellStart(c+1) index the sorted points
    of cell c = i + nx k, in index order.  Rebuilt every step; storage
    grows only when the point count or the grid grows.

    forEachNear(r, f) is the one loop over the 3x3 cells around a position:
    with cellSize at least the kernel support it visits every point within
    the support of r (and more, to be filtered by distance).  The neighbour
    list and the pressure force on the bodies use it.

    Limits: 2D (x-z); a position outside the grid is clamped to the nearest
    cell, so its stencil covers the support only near the grid.

SourceFiles
    cellList.C

\*---------------------------------------------------------------------------*/

#ifndef cellList_H
#define cellList_H

#include "vectorField.H"
#include "labelList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class cellList Declaration
\*---------------------------------------------------------------------------*/

class cellList
{
    // Private Data

        scalar cellSize_;
        scalar x0_;
        scalar z0_;
        label nx_;
        label nz_;

        //- Cell of every point
        DynamicList<label> cellOf_;

        //- Offsets into sorted_, size nCells + 1
        DynamicList<label> cellStart_;

        //- Point indices sorted by cell
        DynamicList<label> sorted_;


public:

    // Constructors

        //- Construct empty
        cellList();


    // Member Functions

        //- Bin points [0, n) of pts (two arrays: a then b) into cells of at
        //  least cellSize.  Points of b get indices na + i.
        void build
        (
            const UList<vector>& a,
            const UList<vector>& b,
            const scalar cellSize
        );

        //- Bin one array
        void build(const UList<vector>& a, const scalar cellSize)
        {
            build(a, UList<vector>(), cellSize);
        }

        label nx() const
        {
            return nx_;
        }

        label nz() const
        {
            return nz_;
        }

        label nCells() const
        {
            return nx_*nz_;
        }

        //- Cell indices (clamped to the grid) of a position
        void cellIJ(const vector& r, label& i, label& k) const
        {
            i = min(max(label((r.x() - x0_)/cellSize_), 0), nx_ - 1);
            k = min(max(label((r.z() - z0_)/cellSize_), 0), nz_ - 1);
        }

        label cellStart(const label c) const
        {
            return cellStart_[c];
        }

        //- Visit every point binned in the 3x3 cells around position r (the
        //  cells clamped to the grid): f(j) for point index j.  Cells are
        //  visited row by row (z, then x), the points of a cell in index
        //  order, so the visiting order is deterministic.
        template<class Visitor>
        void forEachNear(const vector& r, Visitor&& f) const
        {
            label ci, ck;
            cellIJ(r, ci, ck);

            const label iLo = max(ci - 1, 0);
            const label iHi = min(ci + 1, nx_ - 1);
            for (label kk = max(ck - 1, 0); kk <= min(ck + 1, nz_ - 1); ++kk)
            {
                // the cells of a row are contiguous in the sorted points
                const label end = cellStart_[iHi + 1 + nx_*kk];
                for (label s = cellStart_[iLo + nx_*kk]; s < end; ++s)
                {
                    f(sorted_[s]);
                }
            }
        }

        const labelUList& cellOf() const
        {
            return cellOf_;
        }

        const labelUList& sorted() const
        {
            return sorted_;
        }

        //- Sorted order restricted to the first nFirst points (the first
        //  array of build): the order that puts those points in cell order
        void order(const label nFirst, labelList& newToOld) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
