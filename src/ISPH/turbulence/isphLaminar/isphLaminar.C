/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "isphLaminar.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace isphTurbulenceModels
{
    defineTypeNameAndDebug(laminar, 0);
    addToRunTimeSelectionTable(isphTurbulenceModel, laminar, dictionary);
}
}

// ************************************************************************* //
