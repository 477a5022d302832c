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
    Foam::ppeSystemWriter

Description
    Writes the assembled pressure Poisson system of chosen solves, so that
    other solvers can be tried on the very matrices of a run
    (bench/ppeCompare solves them with PETSc's and HYPRE's
    preconditioners).  The file of solve k (counted from 1 in the run) is
    postProcessing/ppeSystem/<time>/ppeSystem_<k>.bin, native byte order:

        char[8]        "ISPHPPE1"
        int32          n, nnz                 rows and non-zeros
        int32[n + 1]   row offsets
        int32[nnz]     columns (sorted within a row)
        float64[nnz]   values
        float64[n]     right side b
        float64[n]     initial guess x0 (the warm start)

    The solve is stopped at |b - A x| <= tolerance |b|.  The log line of
    a written system gives that solve's iterations, preconditioner setups
    (0 where the solver kept one) and wall time.

    Entries: the p dictionary of system/isphSolution
    \verbatim
    p
    {
        ...
        writeSystems    (10 11 12);     // solves to write (optional)
    }
    \endverbatim

SourceFiles
    ppeSystemWriter.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSystemWriter_H
#define ppeSystemWriter_H

#include "dictionary.H"
#include "labelList.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;
class ppeAssembler;

/*---------------------------------------------------------------------------*\
                       Class ppeSystemWriter Declaration
\*---------------------------------------------------------------------------*/

class ppeSystemWriter
{
    // Private Data

        //- Solve numbers to write, ascending
        labelList solves_;


public:

    // Constructors

        //- Read writeSystems from the p dictionary
        explicit ppeSystemWriter(const dictionary& pDict);


    // Member Functions

        //- Whether solve k (from 1) is written
        bool wanted(const label k) const;

        //- The file of solve k at the current time (its folder made)
        fileName file(const Time& runTime, const label k) const;

        //- Write the assembled system of A to file
        static void write(const fileName& file, const ppeAssembler& A);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
