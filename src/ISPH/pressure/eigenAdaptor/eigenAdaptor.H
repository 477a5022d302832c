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

} // End namespace eigen
} // End namespace Foam

#endif

// ************************************************************************* //
