/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Class
    Foam::ppeSolvers::BiCGStabILU

Description
    Eigen's BiCGSTAB with an incomplete-LU preconditioner on the row-major
    PPE matrix, warm-started from the last pressure.  The default PPE
    solver.  Eigen parallelises its row-major sparse products with OpenMP.

    \verbatim
    preconditioner  ILU0;   // ILU0 (zero fill, default) | ILUT (threshold)
    dropTolerance   1e-4;   // ILUT only
    fillFactor      2;      // ILUT only
    \endverbatim

SourceFiles
    BiCGStabILU.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_BiCGStabILU_H
#define ppeSolvers_BiCGStabILU_H

#include "ppeSolver.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class BiCGStabILU
:
    public ppeSolver
{
    // Private Data

        const scalar dropTolerance_;
        const label fillFactor_;

        //- ILUT (Eigen IncompleteLUT) instead of ILU(0)
        const bool threshold_;

        //- Diagonal (Jacobi) instead of ILU(0), for comparison
        const bool diagonal_;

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
