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
#include "fpeGuard.H"

#include <mpi.h>
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <cstdlib>

const Foam::Enum<Foam::ppeSolvers::BoomerAMG::krylovType>
Foam::ppeSolvers::BoomerAMG::krylovTypeNames
({
    { krylovType::BiCGStab, "BiCGStab" },
    { krylovType::GMRES, "GMRES" },
});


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


// * * * * * * * * * * * * * * * * Hierarchy * * * * * * * * * * * * * * * //

struct Foam::ppeSolvers::BoomerAMG::hierarchy
{
    HYPRE_IJMatrix Aij = nullptr;
    HYPRE_ParCSRMatrix parA = nullptr;
    HYPRE_Solver amg = nullptr;
    HYPRE_IJVector bij = nullptr;
    HYPRE_IJVector xij = nullptr;
    HYPRE_ParVector parB = nullptr;
    HYPRE_ParVector parX = nullptr;

    //- Rows of the hierarchy's matrix
    label n = 0;

    //- Row of the hierarchy of each key (-1: none)
    DynamicList<label> rowOfKey;

    //- Row of the hierarchy of each current row (-1: none)
    DynamicList<label> oldRow;

    //- Inverse diagonal of the current rows without a counterpart
    DynamicField<scalar> invDiag;

    //- Solves served, iterations of the first
    label nSolves = 0;
    label firstIterations = 0;

    //- Set up anew before the next solve
    bool stale = true;

    // Scratch for HYPRE's interface (HYPRE_Int = int)
    DynamicList<int> rows;
    DynamicList<int> nCols;

    void clear()
    {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (bij) HYPRE_IJVectorDestroy(bij);
        if (xij) HYPRE_IJVectorDestroy(xij);
        if (Aij) HYPRE_IJMatrixDestroy(Aij);
        amg = nullptr;
        bij = xij = nullptr;
        Aij = nullptr;
        parA = nullptr;
        parB = parX = nullptr;
        n = 0;
        stale = true;
    }

    ~hierarchy()
    {
        clear();
    }

    static scalar* data(HYPRE_ParVector v)
    {
        return hypre_VectorData
        (
            hypre_ParVectorLocalVector(reinterpret_cast<hypre_ParVector*>(v))
        );
    }

    //- z = M r: one V-cycle on the hierarchy's rows, the diagonal elsewhere
    void precondition(const label nRows, const scalar* r, scalar* z) const
    {
        scalar* b = data(parB);
        scalar* x = data(parX);
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            b[i] = 0;
            x[i] = 0;
        }
        #pragma omp parallel for schedule(static)
        for (label row = 0; row < nRows; ++row)
        {
            const label o = oldRow[row];
            if (o >= 0)
            {
                b[o] = r[row];
            }
        }
        HYPRE_BoomerAMGSolve(amg, parA, parB, parX);
        #pragma omp parallel for schedule(static)
        for (label row = 0; row < nRows; ++row)
        {
            const label o = oldRow[row];
            z[row] = (o >= 0) ? x[o] : r[row]*invDiag[row];
        }
    }
};


// * * * * * * * * * * * * * * * * Constructor  * * * * * * * * * * * * * * //

Foam::ppeSolvers::BoomerAMG::BoomerAMG(const dictionary& dict)
:
    ppeSolver(dict),
    strongThreshold_
    (
        dict.getCheckOrDefault<scalar>("strongThreshold", 0.25, scalarMinMax(0, 1))
    ),
    krylov_
    (
        krylovTypeNames.getOrDefault("krylov", dict, krylovType::GMRES)
    ),
    restart_(dict.getCheckOrDefault<label>("restart", 20, labelMinMax(2, 200))),
    reuse_(dict.getCheckOrDefault<label>("reuse", 10, labelMinMax::ge(1))),
    rebuildGrowth_
    (
        dict.getCheckOrDefault<scalar>("rebuildGrowth", 1.5, scalarMinMax::ge(1))
    ),
    hierarchy_(new hierarchy),
    workspace_()
{
    ensureMPI();
}


Foam::ppeSolvers::BoomerAMG::~BoomerAMG()
{}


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


void Foam::ppeSolvers::BoomerAMG::setup(const ppeAssembler& A)
{
    hierarchy& h = *hierarchy_;
    h.clear();

    const label n = A.nRows();
    const labelUList& outer = A.outer();
    h.rows.setSize(n);
    h.nCols.setSize(n);
    for (label row = 0; row < n; ++row)
    {
        h.rows[row] = row;
        h.nCols[row] = outer[row + 1] - outer[row];
    }

    const MPI_Comm comm = MPI_COMM_SELF;
    h.parA = createMatrix(comm, A, h.rows, h.nCols, h.Aij);

    auto makeVector = [&](HYPRE_IJVector& v)
    {
        HYPRE_IJVectorCreate(comm, 0, n - 1, &v);
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(v);
        HYPRE_IJVectorAssemble(v);
        HYPRE_ParVector pv;
        HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&pv));
        return pv;
    };
    h.parB = makeVector(h.bij);
    h.parX = makeVector(h.xij);
    h.n = n;

    h.amg = createPreconditioner(strongThreshold_);
    HYPRE_BoomerAMGSetup(h.amg, h.parA, h.parB, h.parX);

    // Keys of the hierarchy's rows
    const labelUList& keys = A.keys();
    label maxKey = -1;
    for (const label k : keys)
    {
        maxKey = max(maxKey, k);
    }
    h.rowOfKey.setSize(maxKey + 1);
    h.rowOfKey = -1;
    for (label row = 0; row < n; ++row)
    {
        h.rowOfKey[keys[row]] = row;
    }

    h.nSolves = 0;
    h.firstIterations = 0;
    h.stale = false;
}


void Foam::ppeSolvers::BoomerAMG::map(const ppeAssembler& A)
{
    hierarchy& h = *hierarchy_;
    const label n = A.nRows();
    const labelUList& keys = A.keys();
    const labelUList& outer = A.outer();
    const labelUList& inner = A.inner();
    const scalarField& values = A.values();
    const label nKeys = h.rowOfKey.size();

    h.oldRow.setSize(n);
    h.invDiag.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label row = 0; row < n; ++row)
    {
        const label k = keys[row];
        const label o = (k < nKeys) ? h.rowOfKey[k] : -1;
        h.oldRow[row] = o;
        h.invDiag[row] = 0;
        if (o < 0)
        {
            for (label q = outer[row]; q < outer[row + 1]; ++q)
            {
                if (inner[q] == row && values[q] != 0)
                {
                    h.invDiag[row] = 1/values[q];
                }
            }
        }
    }
}


Foam::ppeSolver::performance Foam::ppeSolvers::BoomerAMG::iterate
(
    const ppeAssembler& A,
    UList<scalar>& x
)
{
    hierarchy& h = *hierarchy_;
    const label n = A.nRows();

    A.warmStart(x);

    auto multiply = [&A](const scalar* u, scalar* y) { A.multiply(u, y); };
    auto precondition =
        [&h, n](const scalar* r, scalar* z) { h.precondition(n, r, z); };

    const krylovResult res =
        (krylov_ == krylovType::GMRES)
      ? preconditionedGMRES
        (
            multiply, precondition, n, A.rhs().cdata(), x.data(),
            tolerance_, maxIter_, restart_, gmresWorkspace_
        )
      : preconditionedBiCGStab
        (
            multiply, precondition, n, A.rhs().cdata(), x.data(),
            tolerance_, maxIter_, workspace_
        );

    performance perf;
    perf.iterations = res.iterations;
    perf.residual = std::isfinite(res.residual) ? res.residual : GREAT;
    perf.converged = res.converged;
    return perf;
}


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
    hierarchy& h = *hierarchy_;

    label setups = 0;
    if (h.stale || h.nSolves >= reuse_)
    {
        setup(A);
        ++setups;
    }
    map(A);
    perf = iterate(A, x);

    if (!perf.converged && h.nSolves > 0)
    {
        // A kept hierarchy that fails is replaced at once
        const label its = perf.iterations;
        setup(A);
        ++setups;
        map(A);
        perf = iterate(A, x);
        h.firstIterations = perf.iterations;
        perf.iterations += its;
    }
    else if (h.nSolves == 0)
    {
        h.firstIterations = perf.iterations;
    }
    else if (perf.iterations > rebuildGrowth_*h.firstIterations + 2)
    {
        h.stale = true;
    }
    ++h.nSolves;

    perf.setups = setups;
    return perf;
}


// ************************************************************************* //
