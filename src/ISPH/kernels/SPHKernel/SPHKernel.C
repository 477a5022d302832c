/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "SPHKernel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(SPHKernel, 0);
    defineRunTimeSelectionTable(SPHKernel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPHKernel::SPHKernel(const dictionary&, const scalar h)
:
    h_(h)
{}


// ************************************************************************* //
