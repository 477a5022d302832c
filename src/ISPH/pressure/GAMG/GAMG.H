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
    Foam::ppeSolvers::GAMG

Description
    GMRES (preconditionedGMRES) preconditioned by one V-cycle of our own
    aggregation multigrid (aggregationHierarchy): all of it, setup
    included, threaded with OpenMP.  Like OpenFOAM's GAMG for finite-volume
    matrices, it agglomerates unknowns (here particles) into groups of
    about aggregateSize, sums their equations into a coarse system and
    repeats down to nCellsInCoarsestLevel rows.  The setup costs a few
    products with the matrix and is made for every solve but the second
    of a coupled step, whose matrix is the same (a hash of its row
    offsets and of every 32nd entry tells).

    \verbatim
    p
    {
        solver          GAMG;
        tolerance       1e-8;
        maxIter         200;
        aggregateSize   4;      // particles an aggregate (2 to 16)
        strongThreshold 0.25;   // strength of coupling for aggregation
        nCellsInCoarsestLevel 200;  // rows solved directly (LU)
        nPreSweeps      1;      // l1 Gauss-Seidel sweeps before ...
        nPostSweeps     1;      // ... and after the coarse correction
        restart         20;     // GMRES: Krylov vectors before a restart
        blocks          8;      // smoother and aggregation blocks (1 to 256)
        kCycle          yes;    // coarse levels solved by two GCR steps
        kCycleMinRows   5000;   // ... on level 1 and levels of more rows
    }
    \endverbatim

    The smoother and the aggregation work by `blocks` blocks of rows,
    shared out among the threads, and every sum runs in a fixed order, so
    a solve gives the same bits on any number of threads (threads beyond
    `blocks` idle in the block loops).  More blocks weaken the smoother:
    at 108,000 rows (C-1, d0 = 0.005 m) 2, 8 and 16 blocks take 11.1, 11.4
    and 11.6 iterations a solve.

SourceFiles
    GAMG.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_GAMG_H
#define ppeSolvers_GAMG_H

#include "ppeSolver.H"
#include "aggregationHierarchy.H"
#include "preconditionedGMRES.H"
#include <cstdint>

namespace Foam
{
namespace ppeSolvers
{

class GAMG
:
    public ppeSolver
{
    // Private Data

        //- GMRES: Krylov vectors before a restart
        const label restart_;

        aggregationHierarchy hierarchy_;

        gmresWorkspace workspace_;

        //- A hierarchy is set up, for the matrix of this signature whose
        //  pattern (viewed by the finest level) is at these addresses
        bool kept_;
        uint64_t signature_;
        const label* keptInner_;
        const label* keptOuter_;

        //- The hierarchy of the first solve was printed
        bool reported_;


    // Private Member Functions

        //- Hash of the matrix: its row offsets, every 32nd column and value
        static uint64_t signature(const ppeAssembler& A);

        //- The hierarchy's settings from the dictionary
        static aggregationHierarchy::controls readControls
        (
            const dictionary& dict
        );


public:

    TypeName("GAMG");

    explicit GAMG(const dictionary& dict);

    virtual ~GAMG() = default;

    virtual performance solve(const ppeAssembler& A, UList<scalar>& x);
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif

// ************************************************************************* //
