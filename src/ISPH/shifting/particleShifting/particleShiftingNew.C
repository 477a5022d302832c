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

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::particleShifting> Foam::particleShifting::New
(
    const dictionary& dict
)
{
    const word shiftingType(dict.getOrDefault<word>("type", "Fickian"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(shiftingType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "shifting",
            shiftingType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<particleShifting>(cstrIter()(dict));
}


// ************************************************************************* //
