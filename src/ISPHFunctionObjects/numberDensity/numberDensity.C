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

#include "numberDensity.H"
#include "isphSolver.H"
#include "cellList.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(numberDensity, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        numberDensity,
        dictionary
    );
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::numberDensity::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    writeHeader(os, "Number density sum_j V W_ij of the fluid particles in a box");
    writeHeaderValue(os, "box", box_);
    writeHeaderValue(os, "d0", particles().d0());
    writeCommented(os, "Time");
    writeTabbed(os, "nParticles");
    writeTabbed(os, "mean");
    writeTabbed(os, "min");
    writeTabbed(os, "max");
    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::numberDensity::numberDensity
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    particleFunctionObject(name, runTime, dict),
    writeFile(runTime, name, typeName, dict),
    box_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::numberDensity::read(const dictionary& dict)
{
    particleFunctionObject::read(dict);
    writeFile::read(dict);
    box_ = boundBox(dict.get<List<vector>>("box"), false);

    return true;
}


bool Foam::functionObjects::numberDensity::execute()
{
    return true;
}


bool Foam::functionObjects::numberDensity::write()
{
    const particleSystem& parts = particles();
    const SPHKernel& W = solver().kernel();
    const vectorField& r = parts.position();
    const scalar V = sqr(parts.d0());
    const scalar support = W.support();

    cellList cells;
    cells.build(r, support);

    label n = 0;
    scalar sum = 0, nMin = GREAT, nMax = -GREAT;
    forAll(r, i)
    {
        const vector& ri = r[i];
        if
        (
            ri.x() < box_.min().x() || ri.x() > box_.max().x()
         || ri.z() < box_.min().z() || ri.z() > box_.max().z()
        )
        {
            continue;
        }

        scalar nd = 0;
        cells.forEachNear
        (
            ri,
            [&](const label j)
            {
                const vector d(ri - r[j]);
                const scalar dist = Foam::sqrt(sqr(d.x()) + sqr(d.z()));
                if (dist < support)
                {
                    nd += V*W.W(dist);
                }
            }
        );

        ++n;
        sum += nd;
        nMin = min(nMin, nd);
        nMax = max(nMax, nd);
    }

    const scalar mean = (n > 0) ? sum/n : 0;
    if (n == 0)
    {
        nMin = nMax = 0;
    }

    Log << type() << " " << name() << " write:" << nl
        << "    particles in the box : " << n << nl
        << "    number density mean  : " << mean
        << " (min " << nMin << ", max " << nMax << ")" << nl
        << endl;

    if (writeToFile())
    {
        OFstream& os = file();
        writeFileHeader(os);
        writeCurrentTime(os);
        os  << token::TAB << n
            << token::TAB << mean
            << token::TAB << nMin
            << token::TAB << nMax
            << endl;
    }

    return true;
}


// ************************************************************************* //
