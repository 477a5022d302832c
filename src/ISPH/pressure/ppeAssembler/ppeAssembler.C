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

#include "ppeAssembler.H"
#include "sphOperators.H"
#include "sizeWithHeadroom.H"

namespace
{

// Insert (col, val) into the sorted row cols/vals of length len, merging
// equal columns
inline void insertSorted
(
    Foam::label* cols,
    Foam::scalar* vals,
    Foam::label& len,
    const Foam::label col,
    const Foam::scalar val
)
{
    Foam::label pos = len;
    while (pos > 0 && cols[pos - 1] > col) --pos;
    if (pos > 0 && cols[pos - 1] == col)
    {
        vals[pos - 1] += val;
        return;
    }
    for (Foam::label q = len; q > pos; --q)
    {
        cols[q] = cols[q - 1];
        vals[q] = vals[q - 1];
    }
    cols[pos] = col;
    vals[pos] = val;
    ++len;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ppeAssembler::numberUnknowns
(
    const neighbourList& nl,
    const labelUList& freeSurface
)
{
    const label nFluid = nl.nFluid();

    sizeWithHeadroom(rowOf_, nFluid);
    label nRows = 0;
    for (label i = 0; i < nFluid; ++i)
    {
        rowOf_[i] = freeSurface[i] ? -1 : nRows++;
    }
    sizeWithHeadroom(fluidOf_, nRows);
    for (label i = 0; i < nFluid; ++i)
    {
        if (rowOf_[i] >= 0)
        {
            fluidOf_[rowOf_[i]] = i;
        }
    }

    // Upper bound of the row lengths: pairs + diagonal
    sizeWithHeadroom(outer_, nRows + 1);
    outer_[0] = 0;
    for (label row = 0; row < nRows; ++row)
    {
        const label i = fluidOf_[row];
        outer_[row + 1] = outer_[row] + nl.nNeighbours(i) + 1;
    }

    sizeWithHeadroom(inner_, outer_[nRows]);
    sizeWithHeadroom(values_, outer_[nRows]);
    sizeWithHeadroom(rhs_, nRows);
    sizeWithHeadroom(rhsBase_, nRows);
    sizeWithHeadroom(x0_, nRows);
    sizeWithHeadroom(rowLength_, nRows);
}


void Foam::ppeAssembler::assembleRow
(
    const bool withMatrix,
    const label row,
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const scalarField& divU,
    const scalar deltaT,
    const scalar m,
    const scalar rho,
    const scalar eta2,
    const scalarField& pOld,
    const scalarField& pSurface
)
{
    const label nFluid = nl.nFluid();
    const UList<label>& source = mirrors.source();
    const UList<scalar>& pOffset = mirrors.pOffset();

    const label i = fluidOf_[row];

    if (!withMatrix)
    {
        // Only the mirrors' pressure offsets have changed since the full
        // assembly: its right side less their terms, then theirs
        scalar b = rhsBase_[row];
        for (const label pairI : nl.pairs(i))
        {
            const label j = nl.j(pairI);
            if (nl.isMirror(j))
            {
                const scalar a = isph::laplacianCoeff
                (
                    m, rho, rho, nl.rij(i, pairI), nl.gradW(i, pairI), eta2
                );
                b -= a*pOffset[j - nFluid];
            }
        }
        rhs_[row] = b;
        x0_[row] = pOld[i];
        return;
    }

    const label start = outer_[row];
    label len = 0;

    label* cols = inner_.data() + start;
    scalar* vals = values_.data() + start;

    scalar diag = 0;
    scalar b = -divU[i]/deltaT;
    scalar bBase = b;

    for (const label pairI : nl.pairs(i))
    {
        const label j = nl.j(pairI);
        const scalar a = isph::laplacianCoeff
        (
            m, rho, rho, nl.rij(i, pairI), nl.gradW(i, pairI), eta2
        );

        diag -= a;

        label k = j;
        if (nl.isMirror(j))
        {
            const label mi = j - nFluid;
            k = source[mi];
            b -= a*pOffset[mi];
        }

        const label col = rowOf_[k];
        if (col < 0)
        {
            b -= a*pSurface[k];
            bBase -= a*pSurface[k];
        }
        else
        {
            insertSorted(cols, vals, len, col, a);
        }
    }

    rhs_[row] = b;
    rhsBase_[row] = bBase;
    x0_[row] = pOld[i];

    insertSorted(cols, vals, len, row, diag);
    rowLength_[row] = len;
}


void Foam::ppeAssembler::compactRows()
{
    // Serial, in place: rows only move forward
    const label nRows = rowLength_.size();
    label nnz = 0;
    for (label row = 0; row < nRows; ++row)
    {
        const label start = outer_[row];
        const label len = rowLength_[row];
        for (label q = 0; q < len; ++q)
        {
            inner_[nnz + q] = inner_[start + q];
            values_[nnz + q] = values_[start + q];
        }
        outer_[row] = nnz;
        nnz += len;
    }
    outer_[nRows] = nnz;
    sizeWithHeadroom(inner_, nnz);
    sizeWithHeadroom(values_, nnz);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ppeAssembler::assemble
(
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const labelUList& freeSurface,
    const scalarField& divU,
    const scalar deltaT,
    const scalar m,
    const scalar rho,
    const scalar eta2,
    const scalarField& pOld,
    const scalarField& pSurface,
    const bool rhsOnly
)
{
    if (!rhsOnly)
    {
        numberUnknowns(nl, freeSurface);
    }

    const label nRows = fluidOf_.size();

    #pragma omp parallel for schedule(static)
    for (label row = 0; row < nRows; ++row)
    {
        assembleRow
        (
            !rhsOnly, row, nl, mirrors, divU, deltaT, m, rho, eta2, pOld,
            pSurface
        );
    }

    if (!rhsOnly)
    {
        compactRows();
        keyed_ = false;
    }
}


void Foam::ppeAssembler::setKeys(const labelUList& origId)
{
    const label nRows = fluidOf_.size();
    sizeWithHeadroom(key_, nRows);
    #pragma omp parallel for schedule(static)
    for (label row = 0; row < nRows; ++row)
    {
        key_[row] = origId[fluidOf_[row]];
    }
    keyed_ = true;
}


void Foam::ppeAssembler::multiply(const scalar* x, scalar* y) const
{
    const label nRows = fluidOf_.size();
    const label* outer = outer_.cdata();
    const label* inner = inner_.cdata();
    const scalar* values = values_.cdata();

    #pragma omp parallel for schedule(static)
    for (label row = 0; row < nRows; ++row)
    {
        scalar sum = 0;
        for (label q = outer[row]; q < outer[row + 1]; ++q)
        {
            sum += values[q]*x[inner[q]];
        }
        y[row] = sum;
    }
}


void Foam::ppeAssembler::scatter
(
    const UList<scalar>& x,
    const scalarField& pSurface,
    scalarField& p
) const
{
    const label nFluid = rowOf_.size();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid; ++i)
    {
        const label row = rowOf_[i];
        p[i] = (row >= 0) ? x[row] : pSurface[i];
    }
}


// ************************************************************************* //
