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

#include "waveGauges.H"
#include "isphSolver.H"
#include "Time.H"
#include "MinMax.H"
#include "OStringStream.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(waveGauges, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        waveGauges,
        dictionary
    );
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::waveGauges::fraction(const scalar z) const
{
    const SPHKernel& kernel = solver().kernel();
    const scalar s = kernel.support();
    const scalar s2 = s*s;

    // First particle of the strip with z_j >= z - support
    auto iter = std::lower_bound
    (
        strip_.cbegin(),
        strip_.cend(),
        z - s,
        [](const std::pair<scalar, scalar>& a, const scalar b)
        {
            return a.first < b;
        }
    );

    scalar sum = 0;
    for (; iter != strip_.cend() && iter->first < z + s; ++iter)
    {
        const scalar dz = iter->first - z;
        const scalar r2 = iter->second + dz*dz;
        if (r2 < s2)
        {
            sum += kernel.W(Foam::sqrt(r2));
        }
    }

    return particles().volume()*sum;
}


Foam::scalar Foam::functionObjects::waveGauges::elevation
(
    const scalar xg
) const
{
    const scalar noWater = std::numeric_limits<scalar>::quiet_NaN();

    const vectorField& r = particles().position();
    const scalar s = solver().kernel().support();

    // Particles within the support of the line x = xg
    strip_.clear();
    scalar zLo = GREAT, zHi = -GREAT;
    forAll(r, j)
    {
        const scalar dx = r[j].x() - xg;
        if (mag(dx) < s)
        {
            const scalar zj = r[j].z();
            strip_.emplace_back(zj, dx*dx);
            zLo = min(zLo, zj);
            zHi = max(zHi, zj);
        }
    }

    if (strip_.empty())
    {
        return noWater;
    }

    std::sort
    (
        strip_.begin(),
        strip_.end(),
        [](const std::pair<scalar, scalar>& a, const std::pair<scalar, scalar>& b)
        {
            return a.first < b.first;
        }
    );

    const scalar zTop = hasZMax_ ? zMax_ : zHi + s;
    const scalar zBot = hasZMin_ ? zMin_ : zLo - s;

    if (zTop < zBot)
    {
        return noWater;
    }

    const scalar dz = 0.25*particles().d0();

    scalar zA = zTop;
    scalar CA = fraction(zA);

    if (CA >= threshold_)
    {
        // Water above the scan range: clipped to its top
        return zTop - stillWaterLevel_;
    }

    for (label k = 1; zA > zBot; ++k)
    {
        const scalar zB = max(zTop - k*dz, zBot);
        const scalar CB = fraction(zB);

        if (CB >= threshold_)
        {
            // CA < threshold <= CB, so CB - CA > 0
            const scalar zs = zB + (threshold_ - CB)/(CA - CB)*(zA - zB);
            return zs - stillWaterLevel_;
        }

        zA = zB;
        CA = CB;
    }

    return noWater;
}


void Foam::functionObjects::waveGauges::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    writeHeader(os, "Wave gauges: free-surface elevation eta");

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
    if (hasZMin_)
    {
        writeHeaderValue(os, "zMin", zMin_);
    }
    else
    {
        writeHeader(os, "zMin = lowest particle z near the gauge - support");
    }
    if (hasZMax_)
    {
        writeHeaderValue(os, "zMax", zMax_);
    }
    else
    {
        writeHeader(os, "zMax = highest particle z near the gauge + support");
    }
    writeHeader
    (
        os,
        "eta = z(C = threshold) - stillWaterLevel; nan: no water at the gauge"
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

Foam::functionObjects::waveGauges::waveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    particleFunctionObject(name, runTime, dict),
    writeFile(runTime, name, "surfaceElevation", dict),
    x_(),
    stillWaterLevel_(0),
    zMin_(0),
    zMax_(0),
    hasZMin_(false),
    hasZMax_(false),
    threshold_(0.5)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::waveGauges::read(const dictionary& dict)
{
    particleFunctionObject::read(dict);
    writeFile::read(dict);

    x_ = dict.get<scalarList>("x");
    if (x_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No gauge positions in entry 'x' of function object "
            << name() << exit(FatalIOError);
    }

    // A gauge outside the walls would write nan for ever
    const boundBox& bb = solver().walls().bounds();
    forAll(x_, gaugei)
    {
        if (x_[gaugei] < bb.min().x() || x_[gaugei] > bb.max().x())
        {
            FatalIOErrorInFunction(dict)
                << "Gauge " << gaugei + 1 << " of function object " << name()
                << " at x = " << x_[gaugei] << " lies outside the walls,"
                << " which span x = " << bb.min().x() << " to "
                << bb.max().x() << exit(FatalIOError);
        }
    }

    stillWaterLevel_ = dict.get<scalar>("stillWaterLevel");

    hasZMin_ = dict.readIfPresent("zMin", zMin_);
    hasZMax_ = dict.readIfPresent("zMax", zMax_);

    if (hasZMin_ && hasZMax_ && zMax_ <= zMin_)
    {
        FatalIOErrorInFunction(dict)
            << "zMax " << zMax_ << " is not above zMin " << zMin_
            << " in function object " << name() << exit(FatalIOError);
    }

    threshold_ = dict.getCheckOrDefault<scalar>
    (
        "threshold",
        0.5,
        scalarMinMax(SMALL, 1 - SMALL)
    );

    Info<< type() << " " << name() << ": x " << x_
        << ", stillWaterLevel " << stillWaterLevel_
        << ", threshold " << threshold_;
    if (hasZMin_)
    {
        Info<< ", zMin " << zMin_;
    }
    if (hasZMax_)
    {
        Info<< ", zMax " << zMax_;
    }
    Info<< nl << endl;

    return true;
}


bool Foam::functionObjects::waveGauges::execute()
{
    return true;
}


bool Foam::functionObjects::waveGauges::write()
{
    scalarList eta(x_.size());
    forAll(x_, gaugei)
    {
        eta[gaugei] = elevation(x_[gaugei]);
    }

    Log << type() << " " << name() <<  " write:" << nl;
    forAll(x_, gaugei)
    {
        Log << "    eta" << gaugei + 1 << " (x = " << x_[gaugei] << ") : "
            << eta[gaugei] << nl;
    }
    Log << endl;

    if (writeToFile())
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
