/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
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

    Eigen header: include only from .C files.

\*---------------------------------------------------------------------------*/

#ifndef ILU0Preconditioner_H
#define ILU0Preconditioner_H

#include <Eigen/Sparse>
#include <vector>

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
    std::vector<int> diag_;
    mutable std::vector<int> marker_;
    Eigen::ComputationInfo info_ = Eigen::Success;


public:

    ILU0Preconditioner() = default;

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

        diag_.resize(n);
        marker_.assign(n, -1);
        info_ = Eigen::Success;

        for (int i = 0; i < n; ++i)
        {
            diag_[i] = -1;
            for (int q = outer[i]; q < outer[i + 1]; ++q)
            {
                marker_[inner[q]] = q;
                if (inner[q] == i) diag_[i] = q;
            }
            if (diag_[i] < 0)
            {
                info_ = Eigen::NumericalIssue;
                return *this;
            }

            // Row i: eliminate with the rows k < i of its pattern (IKJ)
            for (int q = outer[i]; q < diag_[i]; ++q)
            {
                const int k = inner[q];
                val[q] /= val[diag_[k]];
                const double lik = val[q];
                for (int r = diag_[k] + 1; r < outer[k + 1]; ++r)
                {
                    const int pos = marker_[inner[r]];
                    if (pos >= 0)
                    {
                        val[pos] -= lik*val[r];
                    }
                }
            }

            if (val[diag_[i]] == 0)
            {
                val[diag_[i]] = 1e-300;
            }

            for (int q = outer[i]; q < outer[i + 1]; ++q)
            {
                marker_[inner[q]] = -1;
            }
        }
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
        const int n = LU_.rows();
        const int* outer = LU_.outerIndexPtr();
        const int* inner = LU_.innerIndexPtr();
        const double* val = LU_.valuePtr();

        x = b;
        // Forward: L y = b (unit diagonal)
        for (int i = 0; i < n; ++i)
        {
            double s = x[i];
            for (int q = outer[i]; q < diag_[i]; ++q)
            {
                s -= val[q]*x[inner[q]];
            }
            x[i] = s;
        }
        // Backward: U x = y
        for (int i = n - 1; i >= 0; --i)
        {
            double s = x[i];
            for (int q = diag_[i] + 1; q < outer[i + 1]; ++q)
            {
                s -= val[q]*x[inner[q]];
            }
            x[i] = s/val[diag_[i]];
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
