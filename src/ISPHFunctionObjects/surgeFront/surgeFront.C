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

#include "surgeFront.H"
#include "isphSolver.H"
#include "Time.H"
#include "MinMax.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(surgeFront, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        surgeFront,
        dictionary
    );
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::surgeFront::front() const
{
    const vectorField& r = particles().position();

    bool found = false;
    scalar xFront = 0;

    forAll(r, i)
    {
        const vector d(r[i] - origin_);

        if ((d & up_) < bedLayer_)
        {
            const scalar x = d & direction_;

            if (!found || x > xFront)
            {
                xFront = x;
                found = true;
            }
        }
    }

    return found ? xFront + 0.5*particles().d0() : 0;
}


void Foam::functionObjects::surgeFront::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    writeHeader(os, "Surge front (Martin & Moyce 1952)");
    writeHeaderValue(os, "origin", origin_);
    writeHeaderValue(os, "direction", direction_);
    writeHeaderValue(os, "a", a_);
    writeHeaderValue(os, "bedLayer", bedLayer_);
    writeHeader(os, "T = t sqrt(2 |g|/a), Z = xFront/a");
    writeCommented(os, "Time");
    writeTabbed(os, "xFront");
    writeTabbed(os, "T");
    writeTabbed(os, "Z");
    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::surgeFront::surgeFront
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    particleFunctionObject(name, runTime, dict),
    writeFile(runTime, name, typeName, dict),
    origin_(Zero),
    direction_(1, 0, 0),
    up_(0, 0, 1),
    a_(1),
    bedLayer_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::surgeFront::read(const dictionary& dict)
{
    particleFunctionObject::read(dict);
    writeFile::read(dict);

    const vector& g = solver().g();
    if (mag(g) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Gravity g " << g << " is zero: the bed level of function"
            << " object " << name() << " is undefined"
            << exit(FatalIOError);
    }
    up_ = -g/mag(g);

    origin_ = dict.get<point>("origin");

    vector dir = dict.get<vector>("direction");
    if (mag(dir) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "direction " << dir << " has no length" << exit(FatalIOError);
    }
    dir /= mag(dir);

    const scalar cosUp = dir & up_;
    if (mag(cosUp) > 1e-6)
    {
        dir -= cosUp*up_;
        if (mag(dir) < SMALL)
        {
            FatalIOErrorInFunction(dict)
                << "direction " << dict.get<vector>("direction")
                << " is parallel to g " << g << exit(FatalIOError);
        }
        dir /= mag(dir);

        WarningInFunction
            << "direction " << dict.get<vector>("direction")
            << " of " << name() << " is not normal to g " << g
            << ": using its component along the bed " << dir << endl;
    }
    direction_ = dir;

    a_ = dict.getCheck<scalar>("a", scalarMinMax::ge(VSMALL));

    bedLayer_ = dict.getCheckOrDefault<scalar>
    (
        "bedLayer",
        2*particles().d0(),
        scalarMinMax::ge(VSMALL)
    );

    Info<< type() << " " << name() << ": origin " << origin_
        << ", direction " << direction_ << ", a " << a_
        << ", bedLayer " << bedLayer_ << nl << endl;

    return true;
}


bool Foam::functionObjects::surgeFront::execute()
{
    return true;
}


bool Foam::functionObjects::surgeFront::write()
{
    const scalar xFront = front();
    const scalar T = time_.value()*sqrt(2*mag(solver().g())/a_);
    const scalar Z = xFront/a_;

    Log << type() << " " << name() <<  " write:" << nl
        << "    xFront : " << xFront << nl
        << "    T      : " << T << nl
        << "    Z      : " << Z << nl
        << endl;

    if (writeToFile())
    {
        OFstream& os = file();

        writeFileHeader(os);

        writeCurrentTime(os);
        os
            << token::TAB << xFront
            << token::TAB << T
            << token::TAB << Z
            << endl;
    }

    return true;
}


// ************************************************************************* //
