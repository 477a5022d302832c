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
        dict.getCheckOrDefault<scalar>
        (
            "tolerance", 1e-8, scalarMinMax(1e-14, 0.1)
        )
    ),
    maxIter_
    (
        dict.getCheckOrDefault<label>("maxIter", 1000, labelMinMax::ge(1))
    )
{}


// ************************************************************************* //
