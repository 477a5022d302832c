/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Description
    Solves a pressure Poisson system written by a run (p.writeSystems,
    ppeSystemWriter) with PETSc: flexible GMRES, right-preconditioned, from
    the run's initial guess, stopped at |b - A x| <= 1e-8 |b| as the run's
    solvers are; the preconditioner from the PETSc options (-pc_type ...).
    One process, no threads.  Prints one line,

        rows=N nonZeros=Z productMs=P setupMs=S solveMs=T iterations=I
        residual=R products=X

    productMs: one MatMult (the mean of 20 after an untimed one); setupMs:
    the preconditioner's setup; solveMs: the Krylov iterations; products:
    (setup + solve)/product.  The figures are those of the last of -reps
    solves (default 3; the first pays for first touches of memory).

Usage
    ppeCompare -f ppeSystem_10.bin -pc_type hypre [-reps 3] [PETSc options]
\*---------------------------------------------------------------------------*/

#include <petscksp.h>
#include <petsctime.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void readOrDie(void *p, size_t size, size_t count, FILE *f)
{
    if (fread(p, size, count, f) != count)
    {
        fprintf(stderr, "ppeCompare: the file is shorter than its header says\n");
        exit(1);
    }
}

int main(int argc, char **argv)
{
    PetscInitialize(&argc, &argv, NULL, NULL);
    char file[PETSC_MAX_PATH_LEN] = "";
    PetscBool given = PETSC_FALSE;
    PetscOptionsGetString(NULL, NULL, "-f", file, sizeof file, &given);
    PetscInt reps = 3;
    PetscOptionsGetInt(NULL, NULL, "-reps", &reps, NULL);
    FILE *f = given ? fopen(file, "rb") : NULL;
    if (!f)
    {
        fprintf(stderr, "ppeCompare: give a readable system with -f FILE\n");
        return 1;
    }
    char magic[8];
    int sizes[2];
    readOrDie(magic, 1, 8, f);
    if (memcmp(magic, "ISPHPPE1", 8) != 0)
    {
        fprintf(stderr, "ppeCompare: %s is not an ISPHPPE1 system\n", file);
        return 1;
    }
    readOrDie(sizes, sizeof(int), 2, f);
    const int n = sizes[0], nnz = sizes[1];
    PetscInt *outer, *inner;
    PetscScalar *values, *rhs, *x0;
    int *o32 = malloc(sizeof(int)*(n + 1)), *i32 = malloc(sizeof(int)*nnz);
    PetscMalloc1(n + 1, &outer);
    PetscMalloc1(nnz, &inner);
    PetscMalloc1(nnz, &values);
    PetscMalloc1(n, &rhs);
    PetscMalloc1(n, &x0);
    readOrDie(o32, sizeof(int), n + 1, f);
    readOrDie(i32, sizeof(int), nnz, f);
    readOrDie(values, sizeof(double), nnz, f);
    readOrDie(rhs, sizeof(double), n, f);
    readOrDie(x0, sizeof(double), n, f);
    fclose(f);
    for (int i = 0; i <= n; ++i) outer[i] = o32[i];
    for (int q = 0; q < nnz; ++q) inner[q] = i32[q];

    Mat A;
    Vec b, xStart, x, r;
    MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n, outer, inner, values, &A);
    VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, rhs, &b);
    VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, x0, &xStart);
    VecDuplicate(b, &x);
    VecDuplicate(b, &r);
    PetscReal bNorm;
    VecNorm(b, NORM_2, &bNorm);

    PetscLogDouble t0, t1, t2;
    MatMult(A, b, r);
    PetscTime(&t0);
    for (int k = 0; k < 20; ++k) MatMult(A, b, r);
    PetscTime(&t1);
    const double product = (t1 - t0)/20;

    double setup = 0, solve = 0;
    PetscInt its = 0;
    PetscReal res = 0;
    for (PetscInt rep = 0; rep < reps; ++rep)
    {
        KSP ksp;
        PC pc;
        KSPCreate(PETSC_COMM_SELF, &ksp);
        KSPSetOperators(ksp, A, A);
        KSPSetType(ksp, KSPFGMRES);
        KSPSetPCSide(ksp, PC_RIGHT);
        KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED);
        KSPSetTolerances(ksp, 1e-8, 0, 1e10, 1000);
        KSPSetInitialGuessNonzero(ksp, PETSC_TRUE);
        KSPSetFromOptions(ksp);
        VecCopy(xStart, x);
        PetscTime(&t0);
        KSPSetUp(ksp);
        KSPGetPC(ksp, &pc);
        PCSetUp(pc);
        PetscTime(&t1);
        KSPSolve(ksp, b, x);
        PetscTime(&t2);
        KSPGetIterationNumber(ksp, &its);
        MatMult(A, x, r);
        VecAYPX(r, -1, b);
        VecNorm(r, NORM_2, &res);
        setup = t1 - t0;
        solve = t2 - t1;
        KSPDestroy(&ksp);
    }
    printf
    (
        "rows=%d nonZeros=%d productMs=%.3f setupMs=%.2f solveMs=%.2f"
        " iterations=%d residual=%.2e products=%.1f\n",
        n, nnz, 1e3*product, 1e3*setup, 1e3*solve, (int)its, res/bNorm,
        (setup + solve)/product
    );
    PetscFinalize();
    return 0;
}
