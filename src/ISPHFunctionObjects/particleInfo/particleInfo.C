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

#include "particleInfo.H"
#include "isphSolver.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleInfo, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        particleInfo,
        dictionary
    );
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::particleInfo::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    writeHeader(os, "Particle information (energies per unit width)");
    writeHeaderValue(os, "d0", particles().d0());
    writeHeaderValue(os, "mass", particles().mass());
    writeHeaderValue(os, "g", solver().g());
    writeCommented(os, "Time");
    writeTabbed(os, "nParticles");
    writeTabbed(os, "nFreeSurface");
    writeTabbed(os, "nMirror");
    writeTabbed(os, "kineticEnergy");
    writeTabbed(os, "potentialEnergy");
    writeTabbed(os, "ppeIterations");
    writeTabbed(os, "ppeResidual");
    writeTabbed(os, "Umax");
    writeTabbed(os, "xUmax");
    writeTabbed(os, "zUmax");
    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleInfo::particleInfo
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    particleFunctionObject(name, runTime, dict),
    writeFile(runTime, name, typeName, dict)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleInfo::read(const dictionary& dict)
{
    particleFunctionObject::read(dict);
    writeFile::read(dict);

    return true;
}


bool Foam::functionObjects::particleInfo::execute()
{
    return true;
}


bool Foam::functionObjects::particleInfo::write()
{
    const particleSystem& parts = particles();
    const isphSolver::stepStats& stats = solver().stats();

    const vectorField& r = parts.position();
    const vectorField& U = parts.U();
    const vector& g = solver().g();

    scalar Ek, Ep;
    energyWatch::particleEnergy(parts, g, Ek, Ep);

    label iMax = -1;
    scalar magSqrUMax = -1;
    forAll(r, i)
    {
        if (magSqr(U[i]) > magSqrUMax)
        {
            magSqrUMax = magSqr(U[i]);
            iMax = i;
        }
    }
    const vector rUmax(iMax >= 0 ? r[iMax] : vector::zero);

    const label nParticles = parts.size();

    Log << type() << " " << name() <<  " write:" << nl
        << "    number of particles : " << nParticles << nl
        << "    free-surface        : " << stats.nSurface << nl
        << "    mirror particles    : " << stats.nMirror << nl
        << "    kinetic energy      : " << Ek << nl
        << "    potential energy    : " << Ep << nl
        << "    PPE iterations      : " << stats.ppe.iterations << nl
        << "    PPE residual        : " << stats.ppe.residual << nl
        << "    maximum speed       : " << stats.Umax << " at " << rUmax << nl
        << endl;

    if (writeToFile())
    {
        OFstream& os = file();

        writeFileHeader(os);

        writeCurrentTime(os);
        os
            << token::TAB << nParticles
            << token::TAB << stats.nSurface
            << token::TAB << stats.nMirror
            << token::TAB << Ek
            << token::TAB << Ep
            << token::TAB << stats.ppe.iterations
            << token::TAB << stats.ppe.residual
            << token::TAB << stats.Umax
            << token::TAB << rUmax.x()
            << token::TAB << rUmax.z()
            << endl;
    }

    return true;
}


// ************************************************************************* //
