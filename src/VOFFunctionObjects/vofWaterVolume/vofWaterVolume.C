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

#include "vofWaterVolume.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(vofWaterVolume, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        vofWaterVolume,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::vofWaterVolume::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Water balance (VOF), per metre of width [m2]");
    writeHeader
    (
        os,
        "domain + out (through the boundary since the start) = total;"
        " change: (total - start)/start [%]"
    );
    writeHeaderValue(os, "start", V0_);
    writeCommented(os, "Time");
    writeTabbed(os, "domain");
    writeTabbed(os, "out");
    writeTabbed(os, "total");
    writeTabbed(os, "change");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::vofWaterVolume::vofWaterVolume
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "waterVolume", dict),
    water_(mesh_, dict),
    thickness_(waterFlux::thickness(mesh_, dict)),
    Vout_(0),
    V0_(-1),
    writtenHeader_(false)
{
    writeFile::read(dict);

    // A restart carries on from the state of the last write
    getProperty("Vout", Vout_);
    getProperty("V0", V0_);
    if (V0_ < 0 && water_.hasAlpha())
    {
        V0_ = water_.inDomain()/thickness_;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::vofWaterVolume::execute()
{
    if (!water_.hasFlux())
    {
        return true;
    }

    const tmp<surfaceScalarField> tflux = water_.flux();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    scalar out = 0;
    forAll(patches, patchi)
    {
        if (!patches[patchi].coupled())
        {
            out += sum(tflux().boundaryField()[patchi]);
        }
    }
    reduce(out, sumOp<scalar>());
    Vout_ += time_.deltaTValue()*out/thickness_;

    if (V0_ < 0)
    {
        // Fields were not there at construction: the start is this step's
        // old time
        const volScalarField& alpha =
            lookupObject<volScalarField>(water_.alphaName());
        V0_ = gSum(alpha.oldTime().primitiveField()*mesh_.V())/thickness_;
    }

    return true;
}


bool Foam::functionObjects::vofWaterVolume::write()
{
    if (!water_.hasAlpha())
    {
        return true;    // not a VOF run (a mesh utility)
    }

    const scalar domain = water_.inDomain()/thickness_;
    const scalar total = domain + Vout_;
    const scalar change = (V0_ > 0) ? 100*(total - V0_)/V0_ : 0;

    Log << type() << " " << name() << ": domain " << domain << " + out "
        << Vout_ << " = " << total << " m2 (start " << V0_ << ", change "
        << change << " %)" << nl << endl;

    if (Pstream::master() && writeToFile())
    {
        OFstream& os = file();
        if (!writtenHeader_)
        {
            writeFileHeader(os);
            writtenHeader_ = true;
        }
        writeCurrentTime(os);
        os  << token::TAB << domain << token::TAB << Vout_
            << token::TAB << total << token::TAB << change << endl;
    }

    setProperty("Vout", Vout_);
    setProperty("V0", V0_);

    return true;
}


// ************************************************************************* //
