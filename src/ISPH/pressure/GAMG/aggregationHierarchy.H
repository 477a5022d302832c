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
    Foam::aggregationHierarchy

Description
    Multigrid hierarchy of a sparse matrix by plain aggregation, and its
    V-cycle, threaded with OpenMP.

    Aggregation: the rows are split into `blocks` contiguous blocks (fewer
    where a block would hold under 1024 rows), a count that does not depend
    on the number of threads: the threads share the blocks out (the
    particles are sorted by cell, so a block is a region of space).
    In each block, in row order, an unaggregated row i starts an aggregate
    and takes up to aggregateSize - 1 of its unaggregated, strongly coupled
    neighbours in the block, strongest first; j is strongly coupled to i when

        -a_ij >= strongThreshold max_k (-a_ik),   k != i.

    A row left without an unaggregated strong neighbour joins the aggregate
    of its strongest neighbour.  The prolongation P is piecewise constant
    (P_iI = 1 when row i is in aggregate I) and the coarse matrix is the
    Galerkin product A_c = P^T A P: A_c(I, J) is the sum of a_ij over i in
    I and j in J.  Levels are added until a level has at most
    nCoarsest rows (its system is solved by LU with partial pivoting) or
    coarsening stalls (a coarsest level above 2 nCoarsest rows is smoothed
    by two symmetric sweeps instead).

    Smoother: l1 Gauss-Seidel (Baker, Falgout, Kolev & Yang 2011) by
    blocks: within a block the newest values, outside it those from before
    the sweep, and the diagonal increased by the block's outside couplings
    sum_{j outside} |a_ij|, which keeps the sweep convergent.  A block is
    processed by one thread, and the blocking is the same on any number of
    threads, so is a sweep; the cycle's sums run in a fixed order
    (fixedOrderSum.H): a solve gives the same bits on 1, 2 or 16 threads.  The V-cycle makes nPreSweeps forward
    sweeps from zero, the coarse correction, nPostSweeps backward sweeps:
    it is a fixed linear operator, a preconditioner for GMRES.

    The matrices of the cycle are kept in single precision (the coarse ones
    summed in double, then rounded): the cycle is a preconditioner, and it
    reads a third fewer bytes; its vectors and sums are in double.

    Nothing is allocated once the row count stops growing.

SourceFiles
    aggregationHierarchy.C

\*---------------------------------------------------------------------------*/

#ifndef aggregationHierarchy_H
#define aggregationHierarchy_H

#include "DynamicField.H"
#include "List.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class aggregationHierarchy Declaration
\*---------------------------------------------------------------------------*/

class aggregationHierarchy
{
public:

    //- Settings
    struct controls
    {
        label blocks = 8;
        label aggregateSize = 4;
        scalar strongThreshold = 0.25;
        label nCoarsest = 200;
        label nPreSweeps = 1;
        label nPostSweeps = 1;
        label maxLevels = 25;
        scalar overCorrection = 1.5;
        bool kCycle = true;
        scalar kCycleTolerance = 0.25;
        //- The K-cycle on the first coarse level and on every coarse
        //  level of at least kCycleMinRows rows; the others take a plain
        //  cycle
        label kCycleMinRows = 5000;
    };


private:

    //- One level: its matrix, smoother data, its link to the next level
    struct level
    {
        label n = 0;

        //- Compressed rows; owned on the coarse levels, a view on the finest
        //  (its pattern; the values are copied in single precision)
        DynamicList<label> outerStore, innerStore;
        DynamicField<scalar> valuesStore;
        DynamicList<float> valuesF;
        const label* outer = nullptr;
        const label* inner = nullptr;
        const float* values = nullptr;

        //- First row of each block (nBlocks + 1)
        DynamicList<label> blockStart;

        //- 1/(a_ii + sum_{j outside i's block} |a_ij|), 0 for a zero row
        DynamicField<scalar> invL1Diag;

        //- Where each row's sorted columns enter its block, reach the
        //  diagonal and leave the block: the first q of row i with
        //  j >= s, with j >= i and with j >= e (block [s, e)), so that a
        //  sweep runs over ranges with no test a column
        DynamicList<label> qIn, qDiag, qOut;

        //- Aggregate (row of the next level) of each row
        DynamicList<label> agg;

        //- First aggregate of each block (the next level's blockStart)
        DynamicList<label> aggBlockStart;

        //- Rows of each aggregate (compressed: memberStart, members)
        DynamicList<label> memberStart, members;

        //- Right side and solution of the cycle on the coarse levels;
        //  the values before a sweep (from the other blocks) on all
        DynamicField<scalar> b, x, snapshot;

        //- K-cycle vectors (coarse levels)
        DynamicField<scalar> v1, v2, w1, w2, r2;
    };


    // Private Data

        controls controls_;

        List<level> levels_;
        label nLevels_;

        //- The coarsest level is solved by LU (else smoothed: coarsening
        //  stalled above 2 nCoarsest rows)
        bool direct_;

        //- LU factors of the coarsest matrix (dense, row-major) and pivots
        DynamicField<scalar> lu_;
        DynamicList<label> pivot_;

        //- Per-thread scratch of the Galerkin product
        List<DynamicList<label>> marker_;


    // Private Member Functions

        //- Blocks of a level of n rows: controls.blocks, fewer where a
        //  block would hold under 1024 rows; the row count alone decides
        //  it, never the thread count
        label blockCount(const label n) const
        {
            return max(label(1), min(controls_.blocks, n/1024));
        }

        //- Loops over more rows than this are threaded (thread start and
        //  barriers cost more than the work on the smaller coarse levels)
        static bool parallel(const label n)
        {
            return n > 2048;
        }

        //- Aggregate level l; returns the coarse row count
        label aggregate(const label l);

        //- Build level l + 1 as P^T A P of level l
        void galerkin(const label l, const label nc);

        //- Blocks and l1 diagonal of level l
        void smootherData(const label l);

        //- Dense LU of the coarsest level
        void factorCoarsest();

        //- Solve with the coarsest level's LU
        void solveCoarsest(const scalar* b, scalar* x) const;

        //- One l1 Gauss-Seidel sweep on level l (x starts from zero when
        //  fromZero)
        void sweep
        (
            const label l,
            const scalar* b,
            scalar* x,
            const bool backward,
            const bool fromZero
        );

        //- V-cycle on level l: x = M b
        void cycle(const label l, const scalar* b, scalar* x);

        //- y = A_l u
        void multiply(const label l, const scalar* u, scalar* y) const;

        //- The solution on coarse level c: a cycle, or with kCycle two
        //  GCR steps preconditioned by a cycle each (the second skipped
        //  when the first reduces the residual kCycleTolerance times)
        void coarseCorrection(const label c, const scalar* b, scalar* x);


public:

    // Constructors

        explicit aggregationHierarchy(const controls& c);


    // Member Functions

        //- Set up for the matrix in compressed rows (kept as a view: the
        //  arrays must outlive the hierarchy's use)
        void setup
        (
            const label n,
            const label* outer,
            const label* inner,
            const scalar* values
        );

        //- z = M r: one V-cycle
        void precondition(const scalar* r, scalar* z);

        label nLevels() const
        {
            return nLevels_;
        }

        //- Rows of level l
        label nRows(const label l) const
        {
            return levels_[l].n;
        }

        const controls& settings() const
        {
            return controls_;
        }

        //- Non-zeros of all levels over those of the finest
        scalar operatorComplexity() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
