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

#include "sparseLU.H"
#include "addToRunTimeSelectionTable.H"
#include "eigenAdaptor.H"
#include "fpeGuard.H"

#include <Eigen/SparseLU>
#include <Eigen/MetisSupport>

namespace Foam
{
namespace ppeSolvers
{
    defineTypeNameAndDebug(sparseLU, 0);
    addToRunTimeSelectionTable(ppeSolver, sparseLU, dictionary);
}
}


struct Foam::ppeSolvers::sparseLU::eigenData
{
    eigen::rowMatrix A;
    eigen::colMatrix Ac;
    Eigen::SparseLU<eigen::colMatrix, Eigen::MetisOrdering<int>> solver;
};


Foam::ppeSolvers::sparseLU::sparseLU(const dictionary& dict)
:
    ppeSolver(dict),
    data_(new eigenData)
{}


Foam::ppeSolvers::sparseLU::~sparseLU()
{}


Foam::ppeSolver::performance Foam::ppeSolvers::sparseLU::solve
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

    eigen::copy(A, data_->A);
    fpeGuard noTraps;
    data_->Ac = data_->A;
    data_->Ac.makeCompressed();

    auto& solver = data_->solver;
    solver.analyzePattern(data_->Ac);
    solver.factorize(data_->Ac);
    perf.setups = 1;

    Eigen::Map<const Eigen::VectorXd> b(A.rhs().cdata(), n);
    Eigen::Map<Eigen::VectorXd> xe(x.data(), n);

    perf.iterations = 1;
    if (solver.info() != Eigen::Success)
    {
        perf.converged = false;
        perf.residual = GREAT;
        return perf;
    }

    xe = solver.solve(b);

    const scalar bNorm = b.norm();
    perf.residual =
        (bNorm > 0) ? (b - data_->A*xe).norm()/bNorm : 0;
    if (!std::isfinite(perf.residual))
    {
        perf.residual = GREAT;
    }
    perf.converged = perf.residual <= max(tolerance_, 1e-10);

    return perf;
}


// ************************************************************************* //
