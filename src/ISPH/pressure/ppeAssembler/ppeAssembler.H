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
    Foam::ppeAssembler

Description
    Assembles the pressure Poisson equation, seed paper eqs. (8), (13) and
    (14) with the reading-notes sign,

        div(grad p/rho)_i = (div u*)_i / dt,

    straight into compressed-row storage whose pattern comes from the
    neighbourList.  Unknowns are the pressures of the fluid particles that
    are not on the free surface (surface particles: Dirichlet value
    pSurface, see freeSurfaceDetector; their terms go to the right side).  With
    a_ij of eq. (14) (negative) the row of particle i is, after a change of
    sign that makes the diagonal positive,

        -sum_j a_ij p_i + sum_{j unknown} a_ij p_j
            = -(div u*)_i/dt - sum_{m mirrors} a_im pOffset_m,

    where a mirror m of source k adds a_im to column k (Neumann rule of
    mirrorParticles), so the matrix is not symmetric.  Columns are sorted
    and merged per row.

SourceFiles
    ppeAssembler.C

\*---------------------------------------------------------------------------*/

#ifndef ppeAssembler_H
#define ppeAssembler_H

#include "neighbourList.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ppeAssembler Declaration
\*---------------------------------------------------------------------------*/

class ppeAssembler
{
    // Private Data

        //- Row of each fluid particle, -1 on the free surface
        DynamicList<label> rowOf_;

        //- Fluid particle of each row
        DynamicList<label> fluidOf_;

        //- Key of each row after setKeys: the particle's origin id (stable
        //  when the particles are reordered)
        DynamicList<label> key_;

        //- setKeys called since the last assemble (else a row's key is its
        //  fluid particle)
        bool keyed_;

        //- Compressed rows (int indices, as Eigen wants)
        DynamicList<label> outer_;
        DynamicList<label> inner_;
        DynamicField<scalar> values_;
        DynamicField<scalar> rhs_;

        //- The right side less the mirrors' pressure-offset terms (what a
        //  right-side-only assembly starts from)
        DynamicField<scalar> rhsBase_;

        //- Initial guess (the last pressure: warm start)
        DynamicField<scalar> x0_;

        //- Scratch: used length of each row before compaction
        DynamicList<label> rowLength_;


    // Private Member Functions

        //- Rows of the unknowns, upper bounds of the row lengths, sizes
        void numberUnknowns
        (
            const neighbourList& nl,
            const labelUList& freeSurface
        );

        //- The row of one unknown (sorted, merged columns) and its right
        //  side, or (withMatrix false) its right side only
        void assembleRow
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
        );

        //- Close the gaps between the rows
        void compactRows();


public:

    // Constructors

        ppeAssembler()
        :
            keyed_(false)
        {}


    // Member Functions

        //- Assemble for the given free-surface flags, velocity divergence,
        //  time step and the previous pressures (warm start).  With
        //  rhsOnly the matrix of the last call is kept and only the right
        //  side and the initial guess are formed again: for a second solve
        //  of the same step after the mirrors' pressure offsets changed
        //  (the acceleration of a coupled body), the other arguments those
        //  of that call.  It visits the mirror pairs alone: the full call
        //  keeps its right side less their terms
        void assemble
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
            const bool rhsOnly = false
        );

        //- Write the solution into the fluid pressures (the Dirichlet
        //  value pSurface at the surface)
        void scatter
        (
            const UList<scalar>& x,
            const scalarField& pSurface,
            scalarField& p
        ) const;

        //- Key the rows by the particles' origin ids (origId), so that a
        //  solver can map a preconditioner kept from an earlier step
        void setKeys(const labelUList& origId);

        //- x = the initial guess x0 (the last pressures) of every row
        void warmStart(UList<scalar>& x) const
        {
            const label n = nRows();
            for (label row = 0; row < n; ++row)
            {
                x[row] = x0_[row];
            }
        }

        //- y = A x with the assembled rows
        void multiply(const scalar* x, scalar* y) const;

        label nRows() const
        {
            return fluidOf_.size();
        }

        label nNonZeros() const
        {
            return inner_.size();
        }

        const labelUList& outer() const
        {
            return outer_;
        }

        const labelUList& inner() const
        {
            return inner_;
        }

        const scalarField& values() const
        {
            return values_;
        }

        const scalarField& rhs() const
        {
            return rhs_;
        }

        const scalarField& x0() const
        {
            return x0_;
        }

        //- Key of each row: its particle's origin id after setKeys, its
        //  fluid particle otherwise
        const labelUList& keys() const
        {
            return keyed_ ? key_ : fluidOf_;
        }

        const labelUList& rowOf() const
        {
            return rowOf_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
