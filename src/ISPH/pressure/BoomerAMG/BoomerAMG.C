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

#include "BoomerAMG.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "eigenAdaptor.H"
#include "fpeGuard.H"

#include <mpi.h>
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_krylov.h>
#include <cstdlib>

namespace Foam
{
namespace ppeSolvers
{
    defineTypeNameAndDebug(BoomerAMG, 0);
    addToRunTimeSelectionTable(ppeSolver, BoomerAMG, dictionary);
}
}


namespace
{

// Start MPI once for HYPRE when the run has not (a serial OpenFOAM run)
void ensureMPI()
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        // Open MPI refuses root without these (singleton start, no mpirun)
        setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
        setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
        // no core binding: the OpenMP threads of the other stages need both
        setenv("OMPI_MCA_hwloc_base_binding_policy", "none", 0);
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        std::atexit
        (
            []()
            {
                int finalised = 0;
                MPI_Finalized(&finalised);
                if (!finalised) MPI_Finalize();
            }
        );
    }
}

} // End anonymous namespace


Foam::ppeSolvers::BoomerAMG::BoomerAMG(const dictionary& dict)
:
    ppeSolver(dict),
    strongThreshold_
    (
        dict.getCheckOrDefault<scalar>("strongThreshold", 0.25, scalarMinMax(0, 1))
    )
{
    ensureMPI();
}


namespace
{

// One V-cycle of BoomerAMG as the preconditioner
HYPRE_Solver createPreconditioner(const Foam::scalar strongThreshold)
{
    HYPRE_Solver precond;
    HYPRE_BoomerAMGCreate(&precond);
    HYPRE_BoomerAMGSetCoarsenType(precond, 8);      // PMIS
    HYPRE_BoomerAMGSetInterpType(precond, 6);       // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(precond, 4);
    HYPRE_BoomerAMGSetAggNumLevels(precond, 1);
    HYPRE_BoomerAMGSetRelaxType(precond, 8);        // l1 Gauss-Seidel
    HYPRE_BoomerAMGSetNumSweeps(precond, 1);
    HYPRE_BoomerAMGSetStrongThreshold(precond, strongThreshold);
    HYPRE_BoomerAMGSetMaxIter(precond, 1);
    HYPRE_BoomerAMGSetTol(precond, 0);
    HYPRE_BoomerAMGSetPrintLevel(precond, 0);
    return precond;
}


// The assembled rows as a HYPRE matrix (rows: 0..n-1; nCols: row lengths)
HYPRE_ParCSRMatrix createMatrix
(
    const MPI_Comm comm,
    const Foam::ppeAssembler& A,
    const Foam::UList<int>& rows,
    Foam::UList<int>& nCols,
    HYPRE_IJMatrix& Aij
)
{
    const int n = A.nRows();
    HYPRE_IJMatrixCreate(comm, 0, n - 1, 0, n - 1, &Aij);
    HYPRE_IJMatrixSetObjectType(Aij, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(Aij, nCols.cdata());
    HYPRE_IJMatrixInitialize(Aij);
    HYPRE_IJMatrixSetValues
    (
        Aij, n, nCols.data(), rows.cdata(), A.inner().cdata(),
        A.values().cdata()
    );
    HYPRE_IJMatrixAssemble(Aij);
    HYPRE_ParCSRMatrix parA;
    HYPRE_IJMatrixGetObject(Aij, reinterpret_cast<void**>(&parA));
    return parA;
}

} // End anonymous namespace


Foam::ppeSolver::performance Foam::ppeSolvers::BoomerAMG::solve
(
    const ppeAssembler& A,
    UList<scalar>& x
)
{
    performance perf;
    const label n = A.nRows();
    if (n == 0)
    {
        return perf;
    }

    fpeGuard noTraps;

    const labelUList& outer = A.outer();
    rows_.setSize(n);
    nCols_.setSize(n);
    for (label row = 0; row < n; ++row)
    {
        rows_[row] = row;
        nCols_[row] = outer[row + 1] - outer[row];
    }

    const MPI_Comm comm = MPI_COMM_SELF;

    HYPRE_IJMatrix Aij;
    HYPRE_ParCSRMatrix parA = createMatrix(comm, A, rows_, nCols_, Aij);

    auto makeVector = [&](const scalar* values, HYPRE_IJVector& v)
    {
        HYPRE_IJVectorCreate(comm, 0, n - 1, &v);
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(v);
        HYPRE_IJVectorSetValues(v, n, rows_.cdata(), values);
        HYPRE_IJVectorAssemble(v);
        HYPRE_ParVector pv;
        HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&pv));
        return pv;
    };

    HYPRE_IJVector bij, xij;
    HYPRE_ParVector parB = makeVector(A.rhs().cdata(), bij);
    HYPRE_ParVector parX = makeVector(A.x0().cdata(), xij);

    HYPRE_Solver precond = createPreconditioner(strongThreshold_);

    HYPRE_Solver solver;
    HYPRE_ParCSRBiCGSTABCreate(comm, &solver);
    HYPRE_BiCGSTABSetTol(solver, tolerance_);
    HYPRE_BiCGSTABSetMaxIter(solver, maxIter_);
    HYPRE_BiCGSTABSetPrintLevel(solver, 0);
    HYPRE_BiCGSTABSetPrecond
    (
        solver,
        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup),
        precond
    );

    HYPRE_ParCSRBiCGSTABSetup(solver, parA, parB, parX);
    HYPRE_ParCSRBiCGSTABSolve(solver, parA, parB, parX);

    HYPRE_Int its = 0;
    HYPRE_Real res = 0;
    HYPRE_BiCGSTABGetNumIterations(solver, &its);
    HYPRE_BiCGSTABGetFinalRelativeResidualNorm(solver, &res);

    HYPRE_IJVectorGetValues(xij, n, rows_.cdata(), x.data());

    HYPRE_ParCSRBiCGSTABDestroy(solver);
    HYPRE_BoomerAMGDestroy(precond);
    HYPRE_IJVectorDestroy(bij);
    HYPRE_IJVectorDestroy(xij);
    HYPRE_IJMatrixDestroy(Aij);

    perf.iterations = its;
    perf.residual = std::isfinite(res) ? scalar(res) : GREAT;
    perf.converged = (perf.residual <= tolerance_) && its < maxIter_;

    return perf;
}


// ************************************************************************* //
