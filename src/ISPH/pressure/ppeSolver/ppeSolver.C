/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "ppeSolver.H"
#include "MinMax.H"

namespace Foam
{
    defineTypeNameAndDebug(ppeSolver, 0);
    defineRunTimeSelectionTable(ppeSolver, dictionary);
}


Foam::ppeSolver::ppeSolver(const dictionary& dict)
:
    tolerance_
    (
        dict.getCheckOrDefault<scalar>("tolerance", 1e-8, scalarMinMax(0, 1))
    ),
    maxIter_
    (
        dict.getCheckOrDefault<label>("maxIter", 1000, labelMinMax::ge(1))
    )
{}


// ************************************************************************* //
