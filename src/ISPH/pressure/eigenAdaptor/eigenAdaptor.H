/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Namespace
    Foam::eigen

Description
    The one header that maps the PPE's compressed rows (OpenFOAM lists) onto
    Eigen.  Included only by the .C files of the PPE solvers and tests, never
    by a header, so that Eigen's names stay out of user code.

\*---------------------------------------------------------------------------*/

#ifndef eigenAdaptor_H
#define eigenAdaptor_H

#include "ppeAssembler.H"

#include <Eigen/Sparse>
#include <cstring>
#include <fenv.h>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace Foam
{
namespace eigen
{

typedef Eigen::SparseMatrix<double, Eigen::RowMajor, int> rowMatrix;
typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> colMatrix;

//- Copy the assembled rows into an Eigen row-major matrix (its storage is
//  reused from step to step)
inline void copy(const ppeAssembler& A, rowMatrix& M)
{
    const int n = A.nRows();
    const int nnz = A.nNonZeros();

    if (M.rows() != n || M.cols() != n)
    {
        M.resize(n, n);
    }
    M.resizeNonZeros(nnz);

    std::memcpy(M.outerIndexPtr(), A.outer().cdata(), (n + 1)*sizeof(int));
    std::memcpy(M.innerIndexPtr(), A.inner().cdata(), nnz*sizeof(int));
    std::memcpy(M.valuePtr(), A.values().cdata(), nnz*sizeof(double));
}

//- Floating-point traps off for the lifetime of the object, on the calling
//  thread and on every OpenMP thread (OpenFOAM enables them with
//  FOAM_SIGFPE; a thread keeps its floating-point environment from one
//  parallel region to the next).  Eigen's Krylov solvers divide by inner
//  products that vanish at a breakdown; without traps that gives a
//  non-finite residual, which the caller reports as a failed solve, instead
//  of killing the run.
class fpeGuard
{
    static const int maxThreads = 256;
    fenv_t env_[maxThreads];
    fenv_t master_;

public:

    fpeGuard()
    {
        feholdexcept(&master_);
        #pragma omp parallel
        {
            int tid = 0;
            #ifdef _OPENMP
            tid = omp_get_thread_num();
            #endif
            if (tid < maxThreads) feholdexcept(&env_[tid]);
        }
    }

    ~fpeGuard()
    {
        #pragma omp parallel
        {
            int tid = 0;
            #ifdef _OPENMP
            tid = omp_get_thread_num();
            #endif
            if (tid < maxThreads)
            {
                feclearexcept(FE_ALL_EXCEPT);
                fesetenv(&env_[tid]);
            }
        }
        feclearexcept(FE_ALL_EXCEPT);
        fesetenv(&master_);
    }
};

} // End namespace eigen
} // End namespace Foam

#endif

// ************************************************************************* //
