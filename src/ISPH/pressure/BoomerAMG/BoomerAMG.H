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
    GMRES (preconditionedGMRES; or BiCGStab, preconditionedBiCGStab, two
    V-cycles an iteration) preconditioned by one V-cycle of
    HYPRE's BoomerAMG (algebraic multigrid), for large cases where ILU(0)
    needs hundreds of iterations: the iteration count of multigrid hardly
    grows with the particle count.

    The multigrid setup costs about as much as a whole solve, and the PPE
    matrix changes little from one step to the next, so a hierarchy is kept
    for up to `reuse` solves (the two solves of a coupled step included).
    The rows of a later matrix are mapped onto the hierarchy's through the
    particles' origin ids (ppeAssembler::setKeys): particles are reordered
    and enter or leave the free surface between steps; a row with no
    counterpart is preconditioned by its diagonal.  The hierarchy is set up
    anew when a solve takes more than rebuildGrowth times the iterations of
    the hierarchy's first solve (plus two), and at once when a solve with a
    kept hierarchy fails.  reuse 1 sets up every solve.

    HYPRE runs serially here (Debian's build has no OpenMP): the V-cycle is
    serial, the products with A and the vector work of the Krylov method use
    the OpenMP threads.  GMRES takes 11.8 iterations (12.8 V-cycles) where
    BiCGStab takes 7.2 (14.4 V-cycles) at 100,352 dam-break particles, and
    its solves of C-1 at d0 = 0.005 m take 5 % less time.  HYPRE is initialised with MPI_COMM_SELF (MPI is started
    if the run has not).

    \verbatim
    p
    {
        solver          BoomerAMG;
        tolerance       1e-8;
        maxIter         200;
        strongThreshold 0.25;   // BoomerAMG strength of connection (2D)
        reuse           10;     // solves one hierarchy serves at most
        rebuildGrowth   1.5;    // iteration growth that triggers a setup
        krylov          GMRES;  // GMRES | BiCGStab
        restart         20;     // GMRES: Krylov vectors before a restart
    }
    \endverbatim

SourceFiles
    BoomerAMG.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_BoomerAMG_H
#define ppeSolvers_BoomerAMG_H

#include "ppeSolver.H"
#include "preconditionedBiCGStab.H"
#include "preconditionedGMRES.H"
#include "Enum.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class BoomerAMG
:
    public ppeSolver
{
public:

    //- The Krylov method around the V-cycle
    enum class krylovType { BiCGStab, GMRES };
    static const Enum<krylovType> krylovTypeNames;


private:

    // Private Data

        const scalar strongThreshold_;

        const krylovType krylov_;

        //- GMRES: Krylov vectors before a restart
        const label restart_;

        //- Solves one hierarchy serves at most
        const label reuse_;

        //- Iteration growth (over the hierarchy's first solve) that
        //  triggers a new setup
        const scalar rebuildGrowth_;

        //- HYPRE's objects of the kept hierarchy
        struct hierarchy;
        std::unique_ptr<hierarchy> hierarchy_;

        bicgstabWorkspace workspace_;
        gmresWorkspace gmresWorkspace_;


    // Private Member Functions

        //- Set up a hierarchy for A
        void setup(const ppeAssembler& A);

        //- Map the rows of A onto the kept hierarchy's
        void map(const ppeAssembler& A);

        //- One BiCGStab solve with the kept hierarchy
        performance iterate(const ppeAssembler& A, UList<scalar>& x);


public:

    TypeName("BoomerAMG");

    explicit BoomerAMG(const dictionary& dict);

    virtual ~BoomerAMG();

    virtual performance solve(const ppeAssembler& A, UList<scalar>& x);
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif

// ************************************************************************* //
