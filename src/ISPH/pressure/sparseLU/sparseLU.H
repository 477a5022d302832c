/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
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
