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
    Foam::ppeSolvers::BiCGStabILU

Description
    Eigen's BiCGSTAB with an incomplete-LU preconditioner on the row-major
    PPE matrix, warm-started from the last pressure.  The default PPE
    solver.  Eigen parallelises its row-major sparse products with OpenMP.

    \verbatim
    preconditioner  ILU0;   // ILU0 (zero fill, default) | ILUT (threshold)
                            // | diagonal (Jacobi)
    dropTolerance   1e-4;   // ILUT only
    fillFactor      2;      // ILUT only
    blocks          8;      // ILU0 only: block-Jacobi blocks (1 to 256)
    \endverbatim

    ILU0 factorises `blocks` blocks of rows, whatever the thread count, so
    a solve gives the same result on any number of threads; Eigen's
    BiCGSTAB sums in a fixed order.

    All three run in tests/regression/ppeSolvers.

SourceFiles
    BiCGStabILU.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_BiCGStabILU_H
#define ppeSolvers_BiCGStabILU_H

#include "ppeSolver.H"
#include "Enum.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class BiCGStabILU
:
    public ppeSolver
{
public:

    //- ILU(0), ILUT (Eigen IncompleteLUT) or diagonal (Jacobi, for
    //  comparison)
    enum class preconditionerType
    {
        ILU0,
        ILUT,
        diagonal
    };

    static const Enum<preconditionerType> preconditionerTypeNames;


private:

    // Private Data

        const scalar dropTolerance_;
        const label fillFactor_;
        const label blocks_;

        //- The preconditioner
        const preconditionerType preconditioner_;

        //- Eigen objects, hidden from the header
        struct eigenData;
        std::unique_ptr<eigenData> data_;


public:

    TypeName("BiCGStabILU");

    explicit BiCGStabILU(const dictionary& dict);

    virtual ~BiCGStabILU();

    virtual performance solve(const ppeAssembler& A, UList<scalar>& x);
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif

// ************************************************************************* //
