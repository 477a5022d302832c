/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "isphTurbulenceModel.H"

namespace Foam
{
    defineTypeNameAndDebug(isphTurbulenceModel, 0);
    defineRunTimeSelectionTable(isphTurbulenceModel, dictionary);
}

// ************************************************************************* //
