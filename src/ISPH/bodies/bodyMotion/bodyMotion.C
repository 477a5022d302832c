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

#include "bodyMotion.H"
#include "planar.H"

namespace Foam
{
    defineTypeNameAndDebug(bodyMotion, 0);
    defineRunTimeSelectionTable(bodyMotion, dictionary);
}


Foam::bodyMotion::bodyMotion(const dictionary& dict)
:
    direction_(dict.getOrDefault<vector>("direction", vector(1, 0, 0)))
{
    isph::makePlanar(direction_);
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'direction' " << direction_ << " of the motion of body "
            << dict.parent().dictName() << " must not be zero in x-z"
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
}


Foam::autoPtr<Foam::bodyMotion> Foam::bodyMotion::New(const dictionary& dict)
{
    const word motionType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(motionType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "bodyMotion",
            motionType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<bodyMotion>(cstrIter()(dict));
}


// ************************************************************************* //
