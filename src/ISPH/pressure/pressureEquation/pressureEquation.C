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

#include "pressureEquation.H"
#include "Time.H"
#include "MinMax.H"
#include <chrono>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pressureEquation::pressureEquation
(
    const Time& runTime,
    const dictionary& schemes,
    const dictionary& pDict,
    const SPHKernel& kernel,
    const scalar d0,
    const scalar V
)
:
    runTime_(runTime),
    source_(schemes, kernel, d0, V),
    assembler_(),
    solver_(ppeSolver::New(pDict)),
    systemWriter_(pDict),
    maxFailures_
    (
        pDict.getCheckOrDefault<label>("maxFailures", 5, labelMinMax::ge(1))
    ),
    nFailures_(0),
    matrixCurrent_(false),
    performance_(),
    iterationsTotal_(0),
    nSolves_(0),
    setupsTotal_(0),
    solveSeconds_(0),
    productSeconds_(0),
    nProducts_(0),
    divU_(),
    pSurface_(),
    x_(),
    y_()
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::pressureEquation::sampleProduct()
{
    const label n = assembler_.nRows();
    if (n == 0 || nSolves_ % 10 != 1)
    {
        return;
    }
    y_.setSize(n);

    // One product untimed (it touches y and brings the matrix into the
    // caches, as a solve's products find it), then the mean of four
    constexpr label nTimed = 4;
    assembler_.multiply(x_.cdata(), y_.data());
    const auto start = std::chrono::steady_clock::now();
    for (label k = 0; k < nTimed; ++k)
    {
        assembler_.multiply(x_.cdata(), y_.data());
    }
    productSeconds_ += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - start
    ).count();
    nProducts_ += nTimed;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pressureEquation::setSource
(
    const scalar dt,
    const scalar V,
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const UList<vector>& U,
    const labelUList& surface,
    const freeSurfaceDetector& detector
)
{
    source_.compute(dt, V, nl, mirrors, U, surface, detector, divU_);
    matrixCurrent_ = false;
}


bool Foam::pressureEquation::solve
(
    const scalar dt,
    const scalar m,
    const scalar rho,
    const scalar eta2,
    const label nSurface,
    const neighbourList& nl,
    const mirrorParticles& mirrors,
    const labelUList& surface,
    const labelUList& origId,
    scalarField& p,
    stageTimes& times
)
{
    {
        stageTimes::timer t(times, stageTimes::PPEASSEMBLY);
        assembler_.assemble
        (
            nl, mirrors, surface, divU_, dt, m, rho, eta2, p, pSurface_,
            matrixCurrent_
        );
        if (!matrixCurrent_)
        {
            assembler_.setKeys(origId);
            matrixCurrent_ = true;
        }
    }

    // The system of a chosen solve written (outside the stages' times)
    const label k = nSolves_ + 1;
    fileName systemFile;
    if (systemWriter_.wanted(k))
    {
        systemFile = systemWriter_.file(runTime_, k);
        ppeSystemWriter::write(systemFile, assembler_);
    }

    {
        stageTimes::timer t(times, stageTimes::PPESOLVE);
        x_.setSize(assembler_.nRows());
        const auto start = std::chrono::steady_clock::now();
        performance_ = solver_->solve(assembler_, x_);
        const scalar seconds = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
        solveSeconds_ += seconds;
        if (!systemFile.empty())
        {
            Info<< "PPE system of solve " << k << " written to "
                << runTime_.relativePath(systemFile) << ": "
                << performance_.iterations << " iterations, "
                << performance_.setups << " setups, "
                << 1e3*seconds << " ms" << endl;
        }
        iterationsTotal_ += performance_.iterations;
        setupsTotal_ += performance_.setups;
        ++nSolves_;
        sampleProduct();
    }

    Info<< "PPE: Solving for p, Final residual = " << performance_.residual
        << ", No Iterations " << performance_.iterations
        << " (" << assembler_.nRows() << " unknowns, "
        << nSurface << " free-surface particles)" << endl;

    if (performance_.converged)
    {
        nFailures_ = 0;
    }
    else
    {
        ++nFailures_;
        WarningInFunction
            << "PPE solve did not converge at time " << runTime_.timeName()
            << ": residual " << performance_.residual << " after "
            << performance_.iterations << " iterations (tolerance "
            << solver_->tolerance() << "); " << nFailures_
            << " consecutive failure(s) of at most " << maxFailures_ << endl;

        if (nFailures_ >= maxFailures_)
        {
            return false;
        }

        // A diverged solve is not used: the step keeps the last pressure
        bool usable = performance_.residual <= 1;
        for (const scalar xi : x_)
        {
            usable = usable && std::isfinite(xi);
        }
        if (!usable)
        {
            Info<< "PPE: the solution is not used; the step keeps the"
                << " pressure of the last step" << endl;
            assembler_.warmStart(x_);
        }
    }

    assembler_.scatter(x_, pSurface_, p);

    return true;
}


void Foam::pressureEquation::printSummary(Ostream& os) const
{
    const label n = max(nSolves_, label(1));
    os  << "PPE solves " << nSolves_ << ", iterations " << iterationsTotal_
        << " (" << scalar(iterationsTotal_)/n << " a solve), setups "
        << setupsTotal_ << nl;
    if (nProducts_ > 0)
    {
        const scalar product = productSeconds_/nProducts_;
        const scalar solve = solveSeconds_/n;
        os  << "PPE product " << 1e3*product << " ms, solve " << 1e3*solve
            << " ms = " << solve/max(product, VSMALL) << " products" << nl;
    }
}


// ************************************************************************* //
