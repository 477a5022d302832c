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

#include "GAMG.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include <cstring>

namespace Foam
{
namespace ppeSolvers
{
    defineTypeNameAndDebug(GAMG, 0);
    addToRunTimeSelectionTable(ppeSolver, GAMG, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::aggregationHierarchy::controls
Foam::ppeSolvers::GAMG::readControls(const dictionary& dict)
{
    // the defaults are those of aggregationHierarchy::controls
    aggregationHierarchy::controls c;
    c.blocks = dict.getCheckOrDefault<label>
    (
        "blocks", c.blocks, labelMinMax(1, 256)
    );
    c.aggregateSize = dict.getCheckOrDefault<label>
    (
        "aggregateSize", c.aggregateSize, labelMinMax(2, 16)
    );
    c.strongThreshold = dict.getCheckOrDefault<scalar>
    (
        "strongThreshold", c.strongThreshold, scalarMinMax(0, 1)
    );
    c.nCoarsest = dict.getCheckOrDefault<label>
    (
        "nCellsInCoarsestLevel", c.nCoarsest, labelMinMax(1, 2000)
    );
    c.nPreSweeps = dict.getCheckOrDefault<label>
    (
        "nPreSweeps", c.nPreSweeps, labelMinMax(0, 10)
    );
    c.nPostSweeps = dict.getCheckOrDefault<label>
    (
        "nPostSweeps", c.nPostSweeps, labelMinMax(0, 10)
    );
    c.overCorrection = dict.getCheckOrDefault<scalar>
    (
        "overCorrection", c.overCorrection, scalarMinMax(0.5, 3)
    );
    c.kCycle = dict.getOrDefault<bool>("kCycle", c.kCycle);
    c.kCycleMinRows = dict.getCheckOrDefault<label>
    (
        "kCycleMinRows", c.kCycleMinRows, labelMinMax(0, labelMax)
    );
    return c;
}


uint64_t Foam::ppeSolvers::GAMG::signature(const ppeAssembler& A)
{
    // A sum of mixed (splitmix64) words, independent of the summation order
    // (the same on any number of threads), over the row offsets and every
    // 32nd value and column.  Two matrices it cannot tell apart can only
    // cost iterations: the kept hierarchy is a preconditioner, the solve
    // is of the new matrix.
    auto mix = [](uint64_t z)
    {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    };
    const label n = A.nRows();
    const label nnz = A.nNonZeros();
    const scalar* values = A.values().cdata();
    const label* inner = A.inner().cdata();
    const label* outer = A.outer().cdata();
    constexpr label stride = 32;
    uint64_t h = 0;
    #pragma omp parallel for schedule(static) reduction(+:h)
    for (label q = 0; q < nnz; q += stride)
    {
        uint64_t bits;
        std::memcpy(&bits, values + q, sizeof bits);
        h += mix(bits ^ (uint64_t(inner[q]) << 32 | uint64_t(q)));
    }
    #pragma omp parallel for schedule(static) reduction(+:h)
    for (label i = 0; i <= n; ++i)
    {
        h += mix((uint64_t(outer[i]) << 32) ^ uint64_t(i) ^ 0x5555ULL);
    }
    return h + mix(uint64_t(n)) + mix(uint64_t(nnz) << 1);
}


// * * * * * * * * * * * * * * * * Constructor  * * * * * * * * * * * * * * //

Foam::ppeSolvers::GAMG::GAMG(const dictionary& dict)
:
    ppeSolver(dict),
    restart_(dict.getCheckOrDefault<label>("restart", 20, labelMinMax(2, 200))),
    hierarchy_(readControls(dict)),
    workspace_(),
    kept_(false),
    signature_(0),
    keptInner_(nullptr),
    keptOuter_(nullptr),
    reported_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::ppeSolver::performance Foam::ppeSolvers::GAMG::solve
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

    // The second solve of a coupled step has the same matrix: keep the
    // hierarchy when the matrix is the same (by its signature) and its
    // pattern, which the finest level views, in the same place
    const uint64_t sig = signature(A);
    if
    (
        !kept_
     || sig != signature_
     || A.inner().cdata() != keptInner_
     || A.outer().cdata() != keptOuter_
    )
    {
        hierarchy_.setup
        (
            n, A.outer().cdata(), A.inner().cdata(), A.values().cdata()
        );
        perf.setups = 1;
        kept_ = true;
        signature_ = sig;
        keptInner_ = A.inner().cdata();
        keptOuter_ = A.outer().cdata();
    }

    A.warmStart(x);

    auto multiply = [&A](const scalar* u, scalar* y) { A.multiply(u, y); };
    auto precondition = [this](const scalar* r, scalar* z)
    {
        hierarchy_.precondition(r, z);
    };

    const krylovResult res = preconditionedGMRES
    (
        multiply, precondition, n, A.rhs().cdata(), x.data(),
        tolerance_, maxIter_, restart_, workspace_,
        hierarchy_.settings().kCycle   // the K-cycle is not a fixed operator
    );

    perf.iterations = res.iterations;
    perf.residual = std::isfinite(res.residual) ? res.residual : GREAT;
    perf.converged = res.converged;

    if (!perf.converged && perf.setups == 0)
    {
        // A kept hierarchy that fails is replaced, and the solve repeated
        kept_ = false;
        const performance again = solve(A, x);
        perf.iterations += again.iterations;
        perf.residual = again.residual;
        perf.converged = again.converged;
        perf.setups = again.setups;
        return perf;
    }

    if (!reported_ || debug)
    {
        Info<< "GAMG: " << hierarchy_.nLevels() << " levels of";
        for (label l = 0; l < hierarchy_.nLevels(); ++l)
        {
            Info<< ' ' << hierarchy_.nRows(l);
        }
        Info<< " rows, operator complexity "
            << hierarchy_.operatorComplexity() << endl;
        reported_ = true;
    }

    return perf;
}


// ************************************************************************* //
