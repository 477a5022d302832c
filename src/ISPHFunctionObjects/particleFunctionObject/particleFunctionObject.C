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

#include "particleFunctionObject.H"
#include "isphSolver.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleFunctionObject, 0);
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

const Foam::isphSolver&
Foam::functionObjects::particleFunctionObject::lookupSolver
(
    const word& name,
    const Time& runTime
)
{
    const isphSolver* ptr =
        runTime.cfindObject<isphSolver>("isphSolver");

    if (!ptr)
    {
        FatalErrorInFunction
            << "Function object " << name << " needs the particles of"
            << " isphLandslideFoam, but there is no isphSolver"
            << " object in the Time registry (run it from the solver)"
            << exit(FatalError);
    }

    return *ptr;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleFunctionObject::particleFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    stateFunctionObject(name, runTime),
    solver_(lookupSolver(name, runTime))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::particleSystem&
Foam::functionObjects::particleFunctionObject::particles() const
{
    return solver_.particles();
}


bool Foam::functionObjects::particleFunctionObject::read
(
    const dictionary& dict
)
{
    return stateFunctionObject::read(dict);
}


// ************************************************************************* //
