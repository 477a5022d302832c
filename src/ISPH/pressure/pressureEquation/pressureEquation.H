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
    Foam::pressureEquation

Description
    The pressure stage of the projection step: the source of eq. (8)
    (ppeSource), the Dirichlet value of the surface particles, the matrix
    of eqs. (13), (14) assembled from the neighbour list (ppeAssembler) and
    its solve by the runtime-selected ppeSolver, warm-started from the
    previous pressure; the solution is scattered into the fluid pressures.

    Rows are keyed by the particles' origin ids (ppeAssembler::setKeys), so
    that a solver may keep its preconditioner between steps.  Every tenth
    solve also times products of its matrix with a vector (the mean of four
    after an untimed one, which brings the matrix into the caches as a
    solve finds it), the unit in which printSummary states the cost of a
    solve.
    A solve that does not converge is reported.  Its solution is used when
    it is finite with a relative residual of at most 1; otherwise the step
    keeps the pressure of the last step.  maxFailures consecutive failures
    make solve() return false (the stability monitor stops the run).

    Entries: the p dictionary of system/isphSolution (ppeSolver, and)
    \verbatim
    p
    {
        solver          BiCGStabILU;
        tolerance       1e-8;
        maxIter         1000;
        maxFailures     5;      // consecutive failed solves that stop the run
        writeSystems    ();     // solves whose system is written
                                // (ppeSystemWriter)
    }
    \endverbatim
    and those of ppeSource in system/isphSchemes.

SourceFiles
    pressureEquation.C

\*---------------------------------------------------------------------------*/

#ifndef pressureEquation_H
#define pressureEquation_H

#include "ppeSource.H"
#include "ppeAssembler.H"
#include "ppeSolver.H"
#include "ppeSystemWriter.H"
#include "stageTimes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                       Class pressureEquation Declaration
\*---------------------------------------------------------------------------*/

class pressureEquation
{
    // Private Data

        const Time& runTime_;

        ppeSource source_;
        ppeAssembler assembler_;
        autoPtr<ppeSolver> solver_;
        ppeSystemWriter systemWriter_;

        const label maxFailures_;
        label nFailures_;

        //- The assembled matrix is that of the current source (setSource):
        //  a second solve of the step assembles its right side only
        bool matrixCurrent_;

        //- Performance of the last solve, iterations of all solves
        ppeSolver::performance performance_;
        label iterationsTotal_;

        // Cost of the solves in products with their own matrix
            label nSolves_;
            label setupsTotal_;
            scalar solveSeconds_;
            scalar productSeconds_;
            label nProducts_;

        // Scratch, sized once

            scalarField divU_;
            scalarField pSurface_;
            DynamicField<scalar> x_;
            DynamicField<scalar> y_;


    // Private Member Functions

        //- Time products with the assembled matrix (every tenth solve:
        //  one untimed, then four timed)
        void sampleProduct();


public:

    // Constructors

        //- Construct from system/isphSchemes and the p dictionary of
        //  system/isphSolution, for the kernel, spacing d0 and volume V
        pressureEquation
        (
            const Time& runTime,
            const dictionary& schemes,
            const dictionary& pDict,
            const SPHKernel& kernel,
            const scalar d0,
            const scalar V
        );


    // Member Functions

        const ppeSource& source() const
        {
            return source_;
        }

        const ppeSolver& solver() const
        {
            return solver_();
        }

        //- Dirichlet values of the surface particles (set by the
        //  free-surface stage)
        scalarField& pSurface()
        {
            return pSurface_;
        }

        //- Eq. (8)'s source for step dt (ppeSource::compute)
        void setSource
        (
            const scalar dt,
            const scalar V,
            const neighbourList& nl,
            const mirrorParticles& mirrors,
            const UList<vector>& U,
            const labelUList& surface,
            const freeSurfaceDetector& detector
        );

        //- Assemble and solve for the walls' current accelerations, with p
        //  as the warm start, and write the solution into p.  False when
        //  maxFailures consecutive solves have failed.  The matrix depends
        //  on the neighbour list and the free surface only, so a second
        //  solve after the same setSource (a coupled body's acceleration
        //  changes the mirrors' pressure offsets, which are on the right
        //  side) keeps it and assembles the right side only
        //  (ppeAssembler::assemble with rhsOnly).
        bool solve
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
        );

        //- Consecutive failed solves
        label nFailures() const
        {
            return nFailures_;
        }

        const ppeSolver::performance& performance() const
        {
            return performance_;
        }

        label iterationsTotal() const
        {
            return iterationsTotal_;
        }

        label nRows() const
        {
            return assembler_.nRows();
        }

        //- Solves, iterations and setups, and the mean solve (its setups
        //  included) in products of its matrix with a vector, e.g.
        //      PPE solves 40, iterations 312 (7.8 a solve), setups 4
        //      PPE product 0.61 ms, solve 21.3 ms = 35 products
        void printSummary(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
