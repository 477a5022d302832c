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
    Foam::ppeSolver

Description
    Solver of the assembled PPE (ppeAssembler), selected at run time in
    system/isphSolution:

    \verbatim
    p
    {
        solver          BiCGStabILU;    // BiCGStabILU | sparseLU | BoomerAMG
        tolerance       1e-8;           // relative residual |b - Ax|/|b|
        maxIter         1000;
    }
    \endverbatim

    A tolerance of 1e-6 is too loose for a surge hitting a wall (the dam
    break goes unstable there).  Each solver documents its own entries;
    maxFailures belongs to pressureEquation.  Only the .C files of the
    concrete solvers include Eigen or HYPRE.

SourceFiles
    ppeSolver.C
    ppeSolverNew.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolver_H
#define ppeSolver_H

#include "ppeAssembler.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class ppeSolver Declaration
\*---------------------------------------------------------------------------*/

class ppeSolver
{
public:

    //- What a solve did
    struct performance
    {
        label iterations = 0;
        scalar residual = 0;
        bool converged = true;
        //- Preconditioner setups (factorisations, hierarchies) it made
        label setups = 0;
    };


protected:

    // Protected Data

        const scalar tolerance_;
        const label maxIter_;


public:

    //- Runtime type information
    TypeName("ppeSolver");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            ppeSolver,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit ppeSolver(const dictionary& dict);

        //- No copy construct
        ppeSolver(const ppeSolver&) = delete;

        //- No copy assignment
        void operator=(const ppeSolver&) = delete;


    // Selectors

        static autoPtr<ppeSolver> New(const dictionary& dict);


    //- Destructor
    virtual ~ppeSolver() = default;


    // Member Functions

        //- Solve; x is the solution per row (starts from the warm start)
        virtual performance solve(const ppeAssembler& A, UList<scalar>& x) = 0;

        scalar tolerance() const
        {
            return tolerance_;
        }

        label maxIter() const
        {
            return maxIter_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
