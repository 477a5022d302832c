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
