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
    Foam::eigen::ILU0Preconditioner

Description
    Incomplete LU factorisation with zero fill-in, ILU(0), as an Eigen
    preconditioner (same interface as Eigen::DiagonalPreconditioner), for
    a row-major sparse matrix with sorted columns and a diagonal in every
    row (the PPE of ppeAssembler).  L (unit diagonal) and U share the
    pattern of the matrix; the factorisation costs about one pass over the
    non-zeros times the row length, far less than Eigen's IncompleteLUT.

    Block Jacobi: the rows are split into a fixed number of contiguous
    blocks (setBlocks, default 8, fewer where a block would hold under
    1000 rows; the particles are cell-sorted, so a block is a region of the
    domain) and each block is factorised and solved on its own, ignoring
    the couplings between blocks.  The threads share the blocks out, so the
    triangular solves, which bound the cost of an iteration, run in
    parallel, and the result does not depend on the thread count.

    Eigen header: include only from .C files.

\*---------------------------------------------------------------------------*/

#ifndef ILU0Preconditioner_H
#define ILU0Preconditioner_H

#include <Eigen/Sparse>
#include <vector>
#include <algorithm>
#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace Foam
{
namespace eigen
{

class ILU0Preconditioner
{
public:

    typedef double Scalar;
    typedef Eigen::Matrix<double, Eigen::Dynamic, 1> Vector;
    typedef int StorageIndex;

    enum
    {
        ColsAtCompileTime = Eigen::Dynamic,
        MaxColsAtCompileTime = Eigen::Dynamic
    };


private:

    Eigen::SparseMatrix<double, Eigen::RowMajor, int> LU_;

    //- Per row: first in-block entry, diagonal, one past the last
    std::vector<int> lo_;
    std::vector<int> diag_;
    std::vector<int> hi_;

    //- Blocks at most
    int maxBlocks_ = 8;

    //- Row ranges of the blocks
    std::vector<int> blockStart_;

    //- Scratch: position of a column in the current row, per block
    std::vector<int> marker_;

    Eigen::ComputationInfo info_ = Eigen::Success;


public:

    ILU0Preconditioner() = default;

    //- Blocks at most (the next factorize uses it)
    void setBlocks(const int nBlocks)
    {
        maxBlocks_ = std::max(1, nBlocks);
    }

    Eigen::Index rows() const
    {
        return LU_.rows();
    }

    Eigen::Index cols() const
    {
        return LU_.cols();
    }

    template<class MatType>
    ILU0Preconditioner& analyzePattern(const MatType&)
    {
        return *this;
    }

    template<class MatType>
    ILU0Preconditioner& factorize(const MatType& A)
    {
        LU_ = A;
        const int n = LU_.rows();
        const int* outer = LU_.outerIndexPtr();
        const int* inner = LU_.innerIndexPtr();
        double* val = LU_.valuePtr();

        const int nBlocks = std::max(1, std::min(maxBlocks_, n/1000));

        blockStart_.resize(nBlocks + 1);
        for (int b = 0; b <= nBlocks; ++b)
        {
            blockStart_[b] = int((long(n)*b)/nBlocks);
        }

        lo_.resize(n);
        diag_.resize(n);
        hi_.resize(n);
        marker_.assign(n, -1);
        int bad = 0;

        #pragma omp parallel for schedule(static, 1) reduction(+:bad)
        for (int b = 0; b < nBlocks; ++b)
        {
            const int r0 = blockStart_[b];
            const int r1 = blockStart_[b + 1];

            for (int i = r0; i < r1; ++i)
            {
                // In-block entries of row i (columns are sorted)
                int q = outer[i];
                while (q < outer[i + 1] && inner[q] < r0) ++q;
                lo_[i] = q;
                diag_[i] = -1;
                while (q < outer[i + 1] && inner[q] < r1)
                {
                    marker_[inner[q]] = q;
                    if (inner[q] == i) diag_[i] = q;
                    ++q;
                }
                hi_[i] = q;

                if (diag_[i] < 0)
                {
                    ++bad;
                    continue;
                }

                // Scale of the row before elimination (for a zero pivot)
                double rowScale = 0;
                for (int p = lo_[i]; p < hi_[i]; ++p)
                {
                    rowScale = std::max(rowScale, std::abs(val[p]));
                }

                // Eliminate with the rows k < i of the pattern (IKJ)
                for (int p = lo_[i]; p < diag_[i]; ++p)
                {
                    const int k = inner[p];
                    val[p] /= val[diag_[k]];
                    const double lik = val[p];
                    for (int r = diag_[k] + 1; r < hi_[k]; ++r)
                    {
                        const int pos = marker_[inner[r]];
                        if (pos >= 0)
                        {
                            val[pos] -= lik*val[r];
                        }
                    }
                }

                // A vanishing pivot would make the preconditioner blow up:
                // fall back to the row's scale (the result stays a valid,
                // if weaker, preconditioner)
                if (std::abs(val[diag_[i]]) <= 1e-12*rowScale)
                {
                    val[diag_[i]] = (rowScale > 0) ? rowScale : 1;
                }

                for (int p = lo_[i]; p < hi_[i]; ++p)
                {
                    marker_[inner[p]] = -1;
                }
            }
        }

        info_ = bad ? Eigen::NumericalIssue : Eigen::Success;
        return *this;
    }

    template<class MatType>
    ILU0Preconditioner& compute(const MatType& A)
    {
        return factorize(A);
    }

    template<class Rhs, class Dest>
    void _solve_impl(const Rhs& b, Dest& x) const
    {
        const int* inner = LU_.innerIndexPtr();
        const double* val = LU_.valuePtr();
        const int nBlocks = int(blockStart_.size()) - 1;

        x = b;

        #pragma omp parallel for schedule(static, 1)
        for (int blk = 0; blk < nBlocks; ++blk)
        {
            const int r0 = blockStart_[blk];
            const int r1 = blockStart_[blk + 1];

            // Forward: L y = b (unit diagonal)
            for (int i = r0; i < r1; ++i)
            {
                double s = x[i];
                for (int q = lo_[i]; q < diag_[i]; ++q)
                {
                    s -= val[q]*x[inner[q]];
                }
                x[i] = s;
            }
            // Backward: U x = y
            for (int i = r1 - 1; i >= r0; --i)
            {
                double s = x[i];
                for (int q = diag_[i] + 1; q < hi_[i]; ++q)
                {
                    s -= val[q]*x[inner[q]];
                }
                x[i] = s/val[diag_[i]];
            }
        }
    }

    template<class Rhs>
    inline const Eigen::Solve<ILU0Preconditioner, Rhs>
    solve(const Eigen::MatrixBase<Rhs>& b) const
    {
        return Eigen::Solve<ILU0Preconditioner, Rhs>(*this, b.derived());
    }

    Eigen::ComputationInfo info()
    {
        return info_;
    }
};

} // End namespace eigen
} // End namespace Foam

#endif

// ************************************************************************* //
