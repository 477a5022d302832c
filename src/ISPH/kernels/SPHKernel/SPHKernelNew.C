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
#include "MinMax.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPHKernel> Foam::SPHKernel::New
(
    const dictionary& dict,
    const scalar d0
)
{
    const word kernelType(dict.getOrDefault<word>("type", "cubicBSpline"));

    // h = 1.3 d0: support 2h = 2.6 d0 holds 21 lattice neighbours (self
    // included), the usual ISPH choice (Shao & Lo; Lind et al.) between
    // accuracy of the operators and cost of the PPE.
    const scalar hByD0
    (
        dict.getCheckOrDefault<scalar>
        (
            "hByD0",
            1.3,
            scalarMinMax(1.0, 3.0)
        )
    );

    Info<< "Selecting SPH kernel " << kernelType
        << " with h/d0 = " << hByD0 << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(kernelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "SPHKernel",
            kernelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<SPHKernel>(cstrIter()(dict, hByD0*d0));
}


// ************************************************************************* //
