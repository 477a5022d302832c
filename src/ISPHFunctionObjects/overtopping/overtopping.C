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

#include "overtopping.H"
#include "isphSolver.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(overtopping, 0);
    addToRunTimeSelectionTable(functionObject, overtopping, dictionary);
}
}


Foam::point Foam::functionObjects::overtopping::crestOfWall
(
    const word& wallName,
    const dictionary& dict
) const
{
    const wallGeometry& walls = solver().walls();
    const label wallI = walls.names().find(wallName);
    if (wallI < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": unknown wall '" << wallName
            << "' in entry 'wall' (walls: " << walls.names() << ')'
            << exit(FatalIOError);
    }

    // The highest edge: the segment whose lower end is highest; the crest
    // line stands at its upstream (smaller x) end
    scalar zBest = -GREAT;
    point best(Zero);
    for (const wallGeometry::segment& s : walls.segments())
    {
        if (s.wall != wallI)
        {
            continue;
        }
        const scalar zLow = min(s.start.z(), s.end.z());
        const point& up = (s.start.x() <= s.end.x()) ? s.start : s.end;
        if
        (
            zLow > zBest + SMALL
         || (mag(zLow - zBest) <= SMALL && up.x() < best.x())
        )
        {
            zBest = zLow;
            best = up;
        }
    }
    return best;
}


void Foam::functionObjects::overtopping::classify()
{
    const particleSystem& ps = particles();
    const vectorField& r = ps.position();
    const labelList& ids = ps.origId();
    seen_ = false;

    nOver_ = 0;
    nReservoir_ = 0;
    forAll(r, i)
    {
        const label id = ids[i];
        const label s = (r[i].x() >= crest_.x()) ? 1 : 0;
        side_[id] = s;
        seen_[id] = true;
        if (s)
        {
            ++nOver_;
        }
        else
        {
            ++nReservoir_;
        }
    }

    // Ids that are gone left the domain through the sink in this step
    forAll(side_, id)
    {
        if (side_[id] >= 0 && !seen_[id])
        {
            if (side_[id] == 1)
            {
                ++nRemovedOver_;
            }
            else
            {
                ++nRemovedElsewhere_;
            }
            side_[id] = -2;
        }
    }
}


Foam::scalar Foam::functionObjects::overtopping::volume() const
{
    return (nOver_ + nRemovedOver_)*particles().volume();
}


void Foam::functionObjects::overtopping::writeFileHeader(Ostream& os)
{
    if (writtenHeader_)
    {
        return;
    }

    writeHeader(os, "Water over the crest line x = crest.x, counted per particle");
    writeHeaderValue(os, "crest", crest_);
    writeHeaderValue(os, "width [m]", width_);
    writeHeaderValue(os, "particle volume per metre [m2]", particles().volume());
    writeHeaderValue(os, "water at the start per metre [m2]", nStart_*particles().volume());
    writeCommented(os, "Time");
    for (const char* col : {"q [m2/s]", "V [m2]", "VL [L]"})
    {
        writeTabbed(os, col);
    }
    os  << endl;

    writtenHeader_ = true;
}


Foam::functionObjects::overtopping::overtopping
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    particleFunctionObject(name, runTime, dict),
    writeFile(runTime, name, typeName, dict),
    crest_(Zero),
    width_(1),
    nOver_(0),
    nRemovedOver_(0),
    nRemovedElsewhere_(0),
    nReservoir_(0),
    nStart_(0),
    Vlast_(0),
    tLast_(runTime.value())
{
    read(dict);

    // Particles are only ever removed: the ids of the start cover the run
    label idMax = -1;
    for (const label id : particles().origId())
    {
        idMax = max(idMax, id);
    }
    side_.setSize(idMax + 1, -1);
    seen_.setSize(idMax + 1);

    // What is over the crest now counts as overtopped; a restart adds what
    // had left the domain before it, from the state of its time
    classify();
    nRemovedOver_ = 0;
    nRemovedElsewhere_ = 0;
    nStart_ = particles().size();
    if (getProperty("nStart", nStart_))
    {
        nRemovedOver_ = getProperty<label>("nRemovedOver");
        nRemovedElsewhere_ = getProperty<label>("nRemovedElsewhere");
    }
    else if (solver().timeControl().restarted())
    {
        WarningInFunction
            << "Function object " << name << ": no state in "
            << time().timeName()/"uniform"/"functionObjects"
            /"functionObjectProperties" << ", so the water that left the"
            << " domain before " << time().timeName() << " s is not counted:"
            << " the volume starts from the " << nOver_ << " particles over"
            << " the crest now" << endl;
    }
    Vlast_ = volume();
}


bool Foam::functionObjects::overtopping::read(const dictionary& dict)
{
    particleFunctionObject::read(dict);
    writeFile::read(dict);

    const bool hasWall = dict.found("wall");
    const bool hasCrest = dict.found("crest");
    if (hasWall == hasCrest)
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": give either 'wall' (the"
            << " wall whose crest is counted) or 'crest' (a point of the"
            << " crest line), not " << (hasWall ? "both" : "neither")
            << exit(FatalIOError);
    }
    crest_ =
        hasWall
      ? crestOfWall(dict.get<word>("wall"), dict)
      : dict.get<point>("crest");

    width_ = dict.getCheckOrDefault<scalar>("width", 1, scalarMinMax::ge(VSMALL));

    Info<< type() << ' ' << name() << ": crest line x = " << crest_.x()
        << " m (crest at z = " << crest_.z() << " m), width " << width_
        << " m" << endl;

    return true;
}


bool Foam::functionObjects::overtopping::execute()
{
    classify();

    // The counts a restart from this time carries on from
    if (time().writeTime())
    {
        setProperty("nStart", nStart_);
        setProperty("nRemovedOver", nRemovedOver_);
        setProperty("nRemovedElsewhere", nRemovedElsewhere_);
    }
    return true;
}


bool Foam::functionObjects::overtopping::write()
{
    const scalar t = time().value();
    const scalar Vp = particles().volume();
    const scalar V = volume();
    const scalar q = (t > tLast_ + VSMALL) ? (V - Vlast_)/(t - tLast_) : 0;

    const label nNow =
        nReservoir_ + nOver_ + nRemovedOver_ + nRemovedElsewhere_;

    Log << type() << ' ' << name() << ": V " << V << " m2 (" << 1000*V*width_
        << " L), q " << q << " m2/s; balance: reservoir "
        << nReservoir_*Vp << " + overtopped " << V << " + lost elsewhere "
        << nRemovedElsewhere_*Vp << " = " << nNow*Vp << " m2 (start "
        << nStart_*Vp << ", difference " << (nNow - nStart_)
        << " particles)" << endl;

    if (writeToFile())
    {
        OFstream& os = file();
        writeFileHeader(os);
        writeCurrentTime(os);
        os  << token::TAB << q << token::TAB << V << token::TAB
            << 1000*V*width_ << endl;
    }

    Vlast_ = V;
    tLast_ = t;

    return true;
}


// ************************************************************************* //
