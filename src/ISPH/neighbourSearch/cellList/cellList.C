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

#include "cellList.H"
#include "sizeWithHeadroom.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cellList::cellList()
:
    cellSize_(1),
    x0_(0),
    z0_(0),
    nx_(1),
    nz_(1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cellList::build
(
    const UList<vector>& a,
    const UList<vector>& b,
    const scalar cellSize
)
{
    const label na = a.size();
    const label n = na + b.size();

    // Bounds of all points
    scalar xMin = GREAT, xMax = -GREAT, zMin = GREAT, zMax = -GREAT;

    #pragma omp parallel for schedule(static) \
        reduction(min:xMin, zMin) reduction(max:xMax, zMax)
    for (label i = 0; i < n; ++i)
    {
        const vector& r = (i < na) ? a[i] : b[i - na];
        xMin = std::min(xMin, r.x());
        xMax = std::max(xMax, r.x());
        zMin = std::min(zMin, r.z());
        zMax = std::max(zMax, r.z());
    }

    if (n == 0)
    {
        xMin = xMax = zMin = zMax = 0;
    }

    cellSize_ = cellSize;
    x0_ = xMin - 0.5*cellSize;
    z0_ = zMin - 0.5*cellSize;
    nx_ = max(label((xMax - x0_)/cellSize) + 1, 1);
    nz_ = max(label((zMax - z0_)/cellSize) + 1, 1);

    const label nCells = nx_*nz_;

    sizeWithHeadroom(cellOf_, n);
    sizeWithHeadroom(cellStart_, nCells + 1);
    sizeWithHeadroom(sorted_, n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        label ci, ck;
        cellIJ((i < na) ? a[i] : b[i - na], ci, ck);
        cellOf_[i] = ci + nx_*ck;
    }

    // Counting sort (serial: memory bound and deterministic)
    for (label c = 0; c <= nCells; ++c)
    {
        cellStart_[c] = 0;
    }
    for (label i = 0; i < n; ++i)
    {
        ++cellStart_[cellOf_[i] + 1];
    }
    for (label c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    // Stable fill: cellStart_[c] serves as the insertion cursor of cell c
    // and is shifted back afterwards
    labelList& start = cellStart_;
    for (label i = 0; i < n; ++i)
    {
        sorted_[start[cellOf_[i]]++] = i;
    }
    for (label c = nCells; c > 0; --c)
    {
        start[c] = start[c - 1];
    }
    start[0] = 0;
}


void Foam::cellList::order(const label nFirst, labelList& newToOld) const
{
    newToOld.setSize(nFirst);
    label k = 0;
    for (const label i : sorted_)
    {
        if (i < nFirst)
        {
            newToOld[k++] = i;
        }
    }
}


// ************************************************************************* //
