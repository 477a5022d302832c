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
    Foam::ppeSolvers::BoomerAMG

Description
    HYPRE's BiCGSTAB preconditioned by BoomerAMG (algebraic multigrid), for
    large cases where ILU(0) needs hundreds of iterations: the iteration
    count of multigrid hardly grows with the particle count.  HYPRE runs
    serially here (Debian's build has no OpenMP); it is initialised with
    MPI_COMM_SELF (MPI is started if the run has not).

    \verbatim
    p
    {
        solver          BoomerAMG;
        tolerance       1e-8;
        maxIter         200;
        strongThreshold 0.25;   // BoomerAMG strength of connection (2D)
    }
    \endverbatim

SourceFiles
    BoomerAMG.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_BoomerAMG_H
#define ppeSolvers_BoomerAMG_H

#include "ppeSolver.H"

namespace Foam
{
namespace ppeSolvers
{

class BoomerAMG
:
    public ppeSolver
{
    // Private Data

        const scalar strongThreshold_;

        // Scratch for HYPRE's interface (HYPRE_Int = int)
        DynamicList<int> rows_;
        DynamicList<int> nCols_;


public:

    TypeName("BoomerAMG");

    explicit BoomerAMG(const dictionary& dict);

    virtual ~BoomerAMG() = default;

    virtual performance solve(const ppeAssembler& A, UList<scalar>& x);
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif

// ************************************************************************* //
