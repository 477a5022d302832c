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
    Foam::ppeSolvers::sparseLU

Description
    Direct sparse LU (Eigen SparseLU) with METIS nested-dissection
    fill-reducing ordering, for hard cases and as a reference.  Its
    residual is measured after the solve and reported like an iterative
    solver's (iterations = 1).

SourceFiles
    sparseLU.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_sparseLU_H
#define ppeSolvers_sparseLU_H

#include "ppeSolver.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class sparseLU
:
    public ppeSolver
{
    // Private Data

        struct eigenData;
        std::unique_ptr<eigenData> data_;


public:

    TypeName("sparseLU");

    explicit sparseLU(const dictionary& dict);

    virtual ~sparseLU();

    virtual performance solve(const ppeAssembler& A, UList<scalar>& x);
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif

// ************************************************************************* //
