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
    Foam::neighbourList

Description
    The one neighbour list of a time step, in compressed-row form: for fluid
    particle i, the pairs pairI of pairs(i) hold the neighbour index j(pairI),
    the vector r_ij = r_i - r_j, W_ij and grad_i W_ij, with a mirror's
    values scaled by its volume weight (mirrorParticles::weight).  Neighbour
    indices below nFluid() are fluid particles; the others are mirror
    particles (j - nFluid()).  Every stage (operators, free surface, PPE
    assembly) reuses it, so the kernel is evaluated once per pair and step:

        for (const label pairI : nl.pairs(i))
        {
            const label j = nl.j(pairI);
            ... nl.W(pairI), nl.rij(i, pairI), nl.gradW(i, pairI) ...
        }

    Built in two passes over the candidates of a cellList of fluid and
    mirror positions (cellList::forEachNear), a count and a fill: j is a
    neighbour of i when
    j != i and |r_ij| < support; a mirror only when i sees it
    (mirrorParticles::visible).  Pairs are ordered by cell, then by index,
    so the list is deterministic whatever the number of threads.  The two
    passes run either with a branch on whether a candidate is kept, which
    a predictor follows on a lattice, or with none (the count adds whether
    it is kept; the fill writes every candidate at the row's cursor and
    advances it by that), which wins once the particles are disordered
    (about two candidates in five kept, in no pattern).  The list is the
    same either way; a build takes the way that was faster when each was
    last timed: the second and third builds try both (the first, which
    touches the lists' memory first, is not timed), every 32nd the other.

    Storage, 2D: per pair j (4 bytes), W_ij (8) and dW/dr/r (8), 20 bytes;
    per fluid particle and mirror the x and z of its position at the build
    (16).  r_ij = r_i - r_j is formed from those positions when asked for,
    and grad_i W_ij = w (dW/dr/r) r_ij (w the mirror's weight, 1 for
    fluid): the same values, to the bit, as the build's and the kernel's
    (SPHKernel::gradW), whatever moves the particles after the build.  So
    a pair is visited with its particle i: rij(i, pairI), gradW(i, pairI).

    Limits: only the fluid particles have rows; the cell size of the
    cellList must be at least the kernel support; the particles lie in the
    x-z plane (y = 0).

SourceFiles
    neighbourList.C

\*---------------------------------------------------------------------------*/

#ifndef neighbourList_H
#define neighbourList_H

#include "cellList.H"
#include "mirrorParticles.H"
#include "SPHKernel.H"
#include "DynamicField.H"
#include "vector2D.H"
#include "labelRange.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class neighbourList Declaration
\*---------------------------------------------------------------------------*/

class neighbourList
{
    // Private Data

        label nFluid_;

        DynamicList<label> offset_;
        DynamicList<label> j_;

        //- x and z of the fluid particles' positions (rows 0 .. nFluid - 1)
        //  and the mirrors' (nFluid on) at the build
        DynamicField<vector2D> position_;

        //- W_ij, the mirror's weight included
        DynamicField<scalar> W_;

        //- dW/dr/r of the pair (the weight not included)
        DynamicField<scalar> dWdrByR_;

        //- Volume weights of the mirrors of the last build
        const UList<scalar>* mirrorWeight_;

        // The passes with a branch on whether a candidate is kept, or
        // without; both give the same list

            //- Builds so far
            label nBuilds_;

            //- Wall time of the last build's passes of each way (branch,
            //  no branch)
            scalar fillSeconds_[2];


public:

    // Constructors

        neighbourList();


    // Member Functions

        //- Build for fluid positions rFluid and the mirrors, with the cell
        //  list already built on (rFluid, mirrors.position())
        void build
        (
            const UList<vector>& rFluid,
            const mirrorParticles& mirrors,
            const wallGeometry& walls,
            const SPHKernel& kernel,
            const cellList& cells
        );

        label nFluid() const
        {
            return nFluid_;
        }

        //- Number of pairs over all particles
        label nPairs() const
        {
            return j_.size();
        }

        //- First pair of particle i (its CSR offset); visit the pairs
        //  through pairs(i)
        label begin(const label i) const
        {
            return offset_[i];
        }

        //- One past the last pair of particle i (the next CSR offset)
        label end(const label i) const
        {
            return offset_[i + 1];
        }

        //- The pairs of particle i, the one way to visit its neighbours:
        //  for (const label pairI : nl.pairs(i)) { nl.j(pairI) ... }
        labelRange pairs(const label i) const
        {
            return labelRange(offset_[i], offset_[i + 1] - offset_[i]);
        }

        //- Number of neighbours of particle i (itself excluded)
        label nNeighbours(const label i) const
        {
            return offset_[i + 1] - offset_[i];
        }

        label j(const label pairI) const
        {
            return j_[pairI];
        }

        bool isMirror(const label j) const
        {
            return j >= nFluid_;
        }

        //- r_ij = r_i - r_j of pair pairI of particle i
        vector rij(const label i, const label pairI) const
        {
            const vector2D& ri = position_[i];
            const vector2D& rj = position_[j_[pairI]];
            return vector(ri.x() - rj.x(), 0, ri.y() - rj.y());
        }

        scalar W(const label pairI) const
        {
            return W_[pairI];
        }

        //- grad_i W_ij of pair pairI of particle i
        vector gradW(const label i, const label pairI) const
        {
            const vector g(dWdrByR_[pairI]*rij(i, pairI));
            const label j = j_[pairI];
            return (j < nFluid_) ? g : (*mirrorWeight_)[j - nFluid_]*g;
        }

        //- CSR offsets, size nFluid() + 1
        const labelUList& offsets() const
        {
            return offset_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
