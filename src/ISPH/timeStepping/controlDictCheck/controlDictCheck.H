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
Function
    Foam::checkControlDict, Foam::checkRunInterval

Description
    Checks of system/controlDict for the entries the solver relies on, as
    FatalIOErrors that name the file, the entry and its line.

    checkControlDict reads the file before Time does: Time's own reading
    divides by writeInterval (writeInterval 0 is a floating-point
    exception, exit 136), so the case directory's controlDict is read as a
    plain dictionary and checked first:
      - deltaT > 0;
      - writeInterval >= 1 with writeControl timeStep, > 0 otherwise;
      - startTime and endTime finite, purgeWrite >= 0.

    checkRunInterval, once Time has resolved startFrom: with stopAt
    endTime, endTime before the time the run starts from is an error
    (endTime -1 ran nothing and ended with exit 0); endTime at that time
    reads and checks the case without a step, and says so.

SourceFiles
    controlDictCheck.C

\*---------------------------------------------------------------------------*/

#ifndef controlDictCheck_H
#define controlDictCheck_H

#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

//- Check <caseDir>/system/controlDict before Time reads it
void checkControlDict(const fileName& caseDir);

//- Check that the run has a time interval to run through
void checkRunInterval(const Time& runTime);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
