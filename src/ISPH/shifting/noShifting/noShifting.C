/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "noShifting.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleShiftings
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(particleShifting, none, dictionary);
}
}


// ************************************************************************* //
