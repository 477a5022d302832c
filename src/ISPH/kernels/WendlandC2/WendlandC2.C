/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "WendlandC2.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPHKernels
{
    defineTypeNameAndDebug(WendlandC2, 0);
    addToRunTimeSelectionTable(SPHKernel, WendlandC2, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPHKernels::WendlandC2::WendlandC2
(
    const dictionary& dict,
    const scalar h
)
:
    SPHKernel(dict, h),
    sigma_(7.0/(4.0*constant::mathematical::pi*h*h))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPHKernels::WendlandC2::W(const scalar r) const
{
    const scalar q = r/h_;

    if (q < 2)
    {
        const scalar s = 1 - 0.5*q;
        return sigma_*s*s*s*s*(2*q + 1);
    }

    return 0;
}


Foam::scalar Foam::SPHKernels::WendlandC2::dWdr(const scalar r) const
{
    const scalar q = r/h_;

    if (q < 2)
    {
        const scalar s = 1 - 0.5*q;
        return -5*sigma_*q*s*s*s/h_;
    }

    return 0;
}


// ************************************************************************* //
