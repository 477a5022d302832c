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

#include "stageTimes.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::FixedList<Foam::word, Foam::stageTimes::nStages>
Foam::stageTimes::names
({
    "neighbourSearch",
    "boundaries",
    "predictor",
    "freeSurface",
    "ppeAssembly",
    "ppeSolve",
    "corrector",
    "shifting",
    "bodies",
    "wallPutBack",
    "sink",
    "stability"
});


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::stageTimes::total() const
{
    scalar sum = 0;
    for (const scalar s : seconds_)
    {
        sum += s;
    }
    return sum;
}


void Foam::stageTimes::print(Ostream& os) const
{
    const scalar sum = max(total(), VSMALL);
    forAll(names, stagei)
    {
        os  << "    " << names[stagei] << " " << seconds_[stagei] << " s ("
            << 100*seconds_[stagei]/sum << " %)" << nl;
    }
}


// ************************************************************************* //
