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

#include "vofWaveGauges.H"
#include "volFields.H"
#include "interpolationCellPoint.H"
#include "MinMax.H"
#include "OStringStream.H"
#include "addToRunTimeSelectionTable.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(vofWaveGauges, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        vofWaveGauges,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::vofWaveGauges::sampleLine
(
    const scalar xg,
    scalarList& alpha
) const
{
    const volScalarField& a = lookupObject<volScalarField>(alphaName_);
    const interpolationCellPoint<scalar> interp(a);

    const boundBox& bb = mesh_.bounds();
    const scalar yMid = 0.5*(bb.min().y() + bb.max().y());
    const label n = alpha.size();

    forAll(alpha, k)
    {
        const scalar z = max(zMax_ - k*dz_, zMin_);
        const point pt(xg, yMid, k == n - 1 ? zMin_ : z);
        const label celli = mesh_.findCell(pt);
        alpha[k] = (celli >= 0) ? interp.interpolate(pt, celli) : -1;
    }

    // Each sample from the processor that holds it (others give -1)
    Pstream::listCombineGather(alpha, maxEqOp<scalar>());
    Pstream::listCombineScatter(alpha);
}


Foam::scalar Foam::functionObjects::vofWaveGauges::elevation
(
    const scalarList& alpha
) const
{
    const scalar noWater = std::numeric_limits<scalar>::quiet_NaN();
    const label n = alpha.size();

    // The first sample held by a cell, from the top
    label k = 0;
    while (k < n && alpha[k] < 0)
    {
        ++k;
    }
    if (k == n)
    {
        return noWater;
    }
    if (alpha[k] >= threshold_)
    {
        return zMax_ - k*dz_ - stillWaterLevel_;
    }

    for (label kb = k + 1; kb < n; ++kb)
    {
        if (alpha[kb] < 0)
        {
            continue;   // no cell (a gap of the mesh): keep the last above
        }
        if (alpha[kb] >= threshold_)
        {
            const scalar za = zMax_ - k*dz_;
            const scalar zb = (kb == n - 1) ? zMin_ : zMax_ - kb*dz_;
            const scalar zs =
                zb + (threshold_ - alpha[kb])/(alpha[k] - alpha[kb])*(za - zb);
            return zs - stillWaterLevel_;
        }
        k = kb;
    }

    return noWater;
}


void Foam::functionObjects::vofWaveGauges::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    writeHeader(os, "Wave gauges (VOF): free-surface elevation eta");
    {
        OStringStream buf;
        buf << "x =";
        for (const scalar xg : x_)
        {
            buf << ' ' << xg;
        }
        writeHeader(os, buf.str());
    }
    writeHeaderValue(os, "stillWaterLevel", stillWaterLevel_);
    writeHeaderValue(os, "threshold", threshold_);
    writeHeaderValue(os, "zMin", zMin_);
    writeHeaderValue(os, "zMax", zMax_);
    writeHeaderValue(os, "dz", dz_);
    writeHeader
    (
        os,
        "eta = z(" + alphaName_ + " = threshold) - stillWaterLevel;"
        " nan: no water at the gauge"
    );

    writeCommented(os, "Time");
    forAll(x_, gaugei)
    {
        writeTabbed(os, "eta" + Foam::name(gaugei + 1));
    }
    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::vofWaveGauges::vofWaveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "surfaceElevation", dict),
    x_(),
    stillWaterLevel_(0),
    alphaName_("alpha.water"),
    threshold_(0.5),
    zMin_(0),
    zMax_(0),
    dz_(0),
    writtenHeader_(false)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::vofWaveGauges::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    x_ = dict.get<scalarList>("x");
    if (x_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No gauge positions in entry 'x' of function object "
            << name() << exit(FatalIOError);
    }

    const boundBox& bb = mesh_.bounds();
    for (const scalar xg : x_)
    {
        if (xg < bb.min().x() || xg > bb.max().x())
        {
            FatalIOErrorInFunction(dict)
                << "Gauge x = " << xg << " of function object " << name()
                << " lies outside the mesh (x from " << bb.min().x()
                << " to " << bb.max().x() << ")" << exit(FatalIOError);
        }
    }

    stillWaterLevel_ = dict.get<scalar>("stillWaterLevel");
    alphaName_ = dict.getOrDefault<word>("alpha", "alpha.water");
    threshold_ = dict.getCheckOrDefault<scalar>
    (
        "threshold", 0.5, scalarMinMax(SMALL, 1 - SMALL)
    );

    zMin_ = dict.getOrDefault<scalar>("zMin", bb.min().z());
    zMax_ = dict.getOrDefault<scalar>("zMax", bb.max().z());
    if (zMax_ <= zMin_)
    {
        FatalIOErrorInFunction(dict)
            << "zMax " << zMax_ << " is not above zMin " << zMin_
            << " in function object " << name() << exit(FatalIOError);
    }
    dz_ = dict.getCheckOrDefault<scalar>
    (
        "dz", (zMax_ - zMin_)/2000, scalarMinMax(VSMALL, zMax_ - zMin_)
    );

    Info<< type() << " " << name() << ": x " << x_
        << ", stillWaterLevel " << stillWaterLevel_
        << ", " << alphaName_ << " = " << threshold_
        << ", z from " << zMin_ << " to " << zMax_ << " in steps of " << dz_
        << nl << endl;

    return true;
}


bool Foam::functionObjects::vofWaveGauges::execute()
{
    return true;
}


bool Foam::functionObjects::vofWaveGauges::write()
{
    if (!foundObject<volScalarField>(alphaName_))
    {
        // Not a VOF run (a mesh utility): nothing to measure
        return true;
    }

    const label nSamples = label(std::ceil((zMax_ - zMin_)/dz_ - 1e-9)) + 1;

    scalarList eta(x_.size());
    scalarList alpha(nSamples);
    forAll(x_, gaugei)
    {
        sampleLine(x_[gaugei], alpha);
        eta[gaugei] = elevation(alpha);
    }

    Log << type() << " " << name() <<  " write:" << nl;
    forAll(x_, gaugei)
    {
        Log << "    eta" << gaugei + 1 << " (x = " << x_[gaugei] << ") : "
            << eta[gaugei] << nl;
    }
    Log << endl;

    if (Pstream::master() && writeToFile())
    {
        OFstream& os = file();
        writeFileHeader(os);
        writeCurrentTime(os);
        for (const scalar e : eta)
        {
            os  << token::TAB << e;
        }
        os  << endl;
    }

    return true;
}


// ************************************************************************* //
