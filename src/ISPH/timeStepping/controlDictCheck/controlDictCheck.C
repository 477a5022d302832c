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
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "controlDictCheck.H"
#include "Time.H"
#include "IFstream.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

void Foam::checkControlDict(const fileName& caseDir)
{
    const fileName path(caseDir/"system"/"controlDict");
    IFstream is(path);
    if (!is.good())
    {
        return;     // Time reports a missing controlDict
    }
    const dictionary dict(is);

    dict.getCheck<scalar>("deltaT", scalarMinMax::ge(VSMALL));

    const word writeControl
    (
        dict.getOrDefault<word>("writeControl", "timeStep")
    );
    if (writeControl == "timeStep")
    {
        dict.getCheck<scalar>("writeInterval", scalarMinMax::ge(1));
    }
    else
    {
        dict.getCheck<scalar>("writeInterval", scalarMinMax::ge(VSMALL));
    }

    const scalarMinMax finite(-GREAT, GREAT);
    dict.getCheckOrDefault<scalar>("startTime", 0, finite);
    dict.getCheckOrDefault<scalar>("endTime", 0, finite);
    dict.getCheckOrDefault<label>("purgeWrite", 0, labelMinMax::ge(0));
}


void Foam::checkRunInterval(const Time& runTime)
{
    const dictionary& dict = runTime.controlDict();
    if (dict.getOrDefault<word>("stopAt", "endTime") != "endTime")
    {
        return;
    }
    const scalar start = runTime.startTime().value();
    const scalar end = runTime.endTime().value();
    if (end < start - 0.5*runTime.deltaTValue())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'endTime' " << end << " is not after the time the run"
            << " starts from, " << start << " (startFrom "
            << dict.getOrDefault<word>("startFrom", "startTime")
            << "): nothing to run.  Set endTime beyond " << start
            << " to run or to continue the case" << exit(FatalIOError);
    }
    if (end < start + 0.5*runTime.deltaTValue())
    {
        Info<< "endTime " << end << " is the time the run starts from:"
            << " the case is read and checked, no step is taken" << nl
            << endl;
    }
}


// ************************************************************************* //
