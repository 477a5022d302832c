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

#include "bodyState.H"
#include "isphSolver.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bodyState, 0);
    addToRunTimeSelectionTable(functionObject, bodyState, dictionary);
}
}


void Foam::functionObjects::bodyState::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    const rigidBody& b = solver().bodies()[bodyI_];
    writeHeader(os, "Body " + b.name() + ": motion and fluid force per unit width");
    writeHeaderValue(os, "mass", b.mass());
    writeHeaderValue(os, "direction", b.motion().direction());
    writeCommented(os, "Time");
    for (const char* col : {"s", "U", "a", "Fx", "Fz", "x", "z"})
    {
        writeTabbed(os, col);
    }
    os  << endl;

    writtenHeader_ = true;
}


Foam::functionObjects::bodyState::bodyState
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    particleFunctionObject(name, runTime, dict),
    writeFile(runTime, name, typeName, dict),
    bodyI_(0)
{
    read(dict);
}


bool Foam::functionObjects::bodyState::read(const dictionary& dict)
{
    particleFunctionObject::read(dict);
    writeFile::read(dict);

    const rigidBodies& bodies = solver().bodies();
    if (bodies.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": the case has no bodies"
            << " (geometryDict has no 'bodies')" << exit(FatalIOError);
    }

    bodyI_ = 0;
    if (dict.found("body"))
    {
        const word bodyName(dict.get<word>("body"));
        bodyI_ = -1;
        for (label i = 0; i < bodies.size(); ++i)
        {
            if (bodies[i].name() == bodyName) bodyI_ = i;
        }
        if (bodyI_ < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Unknown body '" << bodyName << "' in entry 'body'"
                << exit(FatalIOError);
        }
    }

    return true;
}


bool Foam::functionObjects::bodyState::execute()
{
    return true;
}


bool Foam::functionObjects::bodyState::write()
{
    const rigidBody& b = solver().bodies()[bodyI_];
    const bodyMotion::state& st = b.state();
    const vector& F = b.force();
    const point c(b.centroid());

    Log << type() << " " << name() << " write:" << nl
        << "    body " << b.name() << ": s " << st.s << " U " << st.U
        << " a " << st.a << (st.stopped ? " (stopped)" : "") << nl
        << "    fluid force " << F << nl << endl;

    if (writeToFile())
    {
        OFstream& os = file();
        writeFileHeader(os);
        writeCurrentTime(os);
        os  << token::TAB << st.s << token::TAB << st.U << token::TAB << st.a
            << token::TAB << F.x() << token::TAB << F.z()
            << token::TAB << c.x() << token::TAB << c.z() << endl;
    }

    return true;
}


// ************************************************************************* //
