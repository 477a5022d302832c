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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPHKernel::evaluateSquared
(
    const label n,
    const scalar* r2,
    scalar* W,
    scalar* dWdrByR
) const
{
    for (label k = 0; k < n; ++k)
    {
        const scalar r = std::sqrt(r2[k]);
        scalar w, dw;
        evaluate(r, w, dw);
        W[k] = w;
        dWdrByR[k] = (r > VSMALL) ? dw/r : 0;
    }
}


// ************************************************************************* //
