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

#include "BiCGStabILU.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "eigenAdaptor.H"
#include "fpeGuard.H"
#include "ILU0Preconditioner.H"

#include <Eigen/IterativeLinearSolvers>

namespace Foam
{
namespace ppeSolvers
{
    defineTypeNameAndDebug(BiCGStabILU, 0);
    addToRunTimeSelectionTable(ppeSolver, BiCGStabILU, dictionary);
}
}


const Foam::Enum<Foam::ppeSolvers::BiCGStabILU::preconditionerType>
Foam::ppeSolvers::BiCGStabILU::preconditionerTypeNames
({
    { preconditionerType::ILU0, "ILU0" },
    { preconditionerType::ILUT, "ILUT" },
    { preconditionerType::diagonal, "diagonal" },
});


struct Foam::ppeSolvers::BiCGStabILU::eigenData
{
    eigen::rowMatrix A;
    Eigen::BiCGSTAB<eigen::rowMatrix, eigen::ILU0Preconditioner> ilu0;
    Eigen::BiCGSTAB<eigen::rowMatrix, Eigen::IncompleteLUT<double, int>> ilut;
    Eigen::BiCGSTAB<eigen::rowMatrix, Eigen::DiagonalPreconditioner<double>> jacobi;
};


Foam::ppeSolvers::BiCGStabILU::BiCGStabILU(const dictionary& dict)
:
    ppeSolver(dict),
    dropTolerance_
    (
        dict.getCheckOrDefault<scalar>("dropTolerance", 1e-4, scalarMinMax::ge(0))
    ),
    fillFactor_
    (
        dict.getCheckOrDefault<label>("fillFactor", 2, labelMinMax::ge(1))
    ),
    blocks_
    (
        dict.getCheckOrDefault<label>("blocks", 8, labelMinMax(1, 256))
    ),
    preconditioner_
    (
        preconditionerTypeNames.getOrDefault
        (
            "preconditioner",
            dict,
            preconditionerType::ILU0
        )
    ),
    data_(new eigenData)
{
    data_->ilut.preconditioner().setDroptol(dropTolerance_);
    data_->ilut.preconditioner().setFillfactor(fillFactor_);
    data_->ilu0.preconditioner().setBlocks(blocks_);
}


Foam::ppeSolvers::BiCGStabILU::~BiCGStabILU()
{}


Foam::ppeSolver::performance Foam::ppeSolvers::BiCGStabILU::solve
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

    Eigen::Map<const Eigen::VectorXd> b(A.rhs().cdata(), n);
    Eigen::Map<const Eigen::VectorXd> x0(A.x0().cdata(), n);
    Eigen::Map<Eigen::VectorXd> xe(x.data(), n);

    if (b.squaredNorm() == 0)
    {
        xe.setZero();
        return perf;
    }

    auto run = [&](auto& solver)
    {
        solver.setTolerance(tolerance_);
        solver.setMaxIterations(maxIter_);
        solver.compute(data_->A);
        perf.setups = 1;
        xe = solver.solveWithGuess(b, x0);
        perf.iterations = solver.iterations();
        perf.residual = solver.error();
        perf.converged =
            (solver.info() == Eigen::Success) && std::isfinite(perf.residual);
        if (!std::isfinite(perf.residual))
        {
            perf.residual = GREAT;
        }
    };

    switch (preconditioner_)
    {
        case preconditionerType::ILU0:
            run(data_->ilu0);
            break;
        case preconditionerType::ILUT:
            run(data_->ilut);
            break;
        case preconditionerType::diagonal:
            run(data_->jacobi);
            break;
    }

    return perf;
}


// ************************************************************************* //
