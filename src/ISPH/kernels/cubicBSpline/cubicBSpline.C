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

#include "cubicBSpline.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPHKernels
{
    defineTypeNameAndDebug(cubicBSpline, 0);
    addToRunTimeSelectionTable(SPHKernel, cubicBSpline, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPHKernels::cubicBSpline::cubicBSpline
(
    const dictionary& dict,
    const scalar h
)
:
    SPHKernel(dict, h),
    sigma_(15.0/(7.0*constant::mathematical::pi*h*h))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPHKernels::cubicBSpline::W(const scalar r) const
{
    const scalar q = r/h_;

    if (q < 1)
    {
        return sigma_*(2.0/3.0 - q*q + 0.5*q*q*q);
    }
    else if (q < 2)
    {
        const scalar s = 2 - q;
        return sigma_*s*s*s/6.0;
    }

    return 0;
}


Foam::scalar Foam::SPHKernels::cubicBSpline::dWdr(const scalar r) const
{
    const scalar q = r/h_;

    if (q < 1)
    {
        return sigma_*(-2*q + 1.5*q*q)/h_;
    }
    else if (q < 2)
    {
        const scalar s = 2 - q;
        return -sigma_*0.5*s*s/h_;
    }

    return 0;
}


void Foam::SPHKernels::cubicBSpline::evaluate
(
    const scalar r,
    scalar& w,
    scalar& dw
) const
{
    // The operations of W and dWdr, so the values are the same to the bit
    const scalar q = r/h_;

    if (q < 1)
    {
        w = sigma_*(2.0/3.0 - q*q + 0.5*q*q*q);
        dw = sigma_*(-2*q + 1.5*q*q)/h_;
    }
    else if (q < 2)
    {
        const scalar s = 2 - q;
        w = sigma_*s*s*s/6.0;
        dw = -sigma_*0.5*s*s/h_;
    }
    else
    {
        w = 0;
        dw = 0;
    }
}


// ************************************************************************* //
