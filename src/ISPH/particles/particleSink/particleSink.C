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

#include "particleSink.H"
#include "fluidRegions.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::pointField Foam::particleSink::readRegion(const dictionary& dict)
{
    const word type(dict.get<word>("type"));

    pointField poly;
    if (type == "box")
    {
        point lo, hi;
        fluidRegions::boxCorners(dict, lo, hi);
        poly = pointField
        ({
            point(lo.x(), 0, lo.z()),
            point(hi.x(), 0, lo.z()),
            point(hi.x(), 0, hi.z()),
            point(lo.x(), 0, hi.z())
        });
    }
    else if (type == "polygon")
    {
        poly = dict.get<pointField>("points");
        if (poly.size() < 3)
        {
            FatalIOErrorInFunction(dict)
                << "Sink region " << dict.dictName() << ": 'points' needs"
                << " at least 3 points, it has " << poly.size()
                << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Unknown type '" << type << "' of sink region "
            << dict.dictName() << "; valid types: 2(box polygon)"
            << exit(FatalIOError);
    }

    for (const point& p : poly)
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.z()))
        {
            FatalIOErrorInFunction(dict)
                << "Sink region " << dict.dictName() << ": a point is not"
                << " finite: " << p << exit(FatalIOError);
        }
    }

    return poly;
}


Foam::label Foam::particleSink::region(const vector& r) const
{
    forAll(polygons_, regionI)
    {
        const boundBox& bb = bounds_[regionI];
        if
        (
            r.x() >= bb.min().x() && r.x() <= bb.max().x()
         && r.z() >= bb.min().z() && r.z() <= bb.max().z()
         && fluidRegions::inside(polygons_[regionI], r)
        )
        {
            return regionI;
        }
    }
    return -1;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleSink::particleSink()
:
    dict_(),
    names_(),
    polygons_(),
    bounds_(),
    nLeft_(0),
    nSunk_(),
    drop_(),
    remove_(),
    nSunkStep_()
{}


Foam::particleSink::particleSink(const dictionary& sinksDict)
:
    particleSink()
{
    dict_ = sinksDict;

    DynamicList<word> names;
    DynamicList<pointField> polygons;
    for (const entry& e : sinksDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(sinksDict)
                << "Entry '" << e.keyword() << "' of " << sinksDict.name()
                << " is not a dictionary: each sink region is"
                << " name { type box|polygon; ... }" << exit(FatalIOError);
        }
        names.append(e.keyword());
        polygons.append(readRegion(e.dict()));
    }

    names_.transfer(names);
    polygons_.transfer(polygons);
    bounds_.setSize(polygons_.size());
    forAll(polygons_, regionI)
    {
        bounds_[regionI] = boundBox(polygons_[regionI]);
    }
    nSunk_.setSize(names_.size(), 0);
    nSunkStep_.setSize(names_.size(), 0);

    if (names_.size())
    {
        Info<< "Sink regions:";
        forAll(names_, regionI)
        {
            Info<< ' ' << names_[regionI] << " (" << polygons_[regionI].size()
                << " points, x " << bounds_[regionI].min().x() << " to "
                << bounds_[regionI].max().x() << ')';
        }
        Info<< endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleSink::checkEmpty(const UList<vector>& r) const
{
    labelList nInside(names_.size(), 0);
    for (const vector& ri : r)
    {
        const label regionI = region(ri);
        if (regionI >= 0)
        {
            ++nInside[regionI];
        }
    }

    forAll(names_, regionI)
    {
        if (nInside[regionI])
        {
            FatalIOErrorInFunction(dict_.subDict(names_[regionI]))
                << "Sink region " << names_[regionI] << " holds "
                << nInside[regionI] << " fluid particle(s) at the start of"
                << " the run: a sink must lie where the water only goes"
                << " later (move its points out of the fluid)"
                << exit(FatalIOError);
        }
    }
}


Foam::label Foam::particleSink::apply
(
    const wallGeometry& walls,
    const scalar support,
    particleSystem& particles
)
{
    const boundBox& bb = walls.bounds();
    const bool domain = !walls.segments().empty() && bb.valid();
    if (!domain && polygons_.empty())
    {
        return 0;
    }
    const scalar xMin = domain ? bb.min().x() - support : -GREAT;
    const scalar xMax = domain ? bb.max().x() + support : GREAT;
    const scalar zMin = domain ? bb.min().z() - support : -GREAT;
    const scalar zMax =
        domain ? bb.max().z() + max(bb.span().z(), support) : GREAT;

    const vectorField& r = particles.position();
    const label n = r.size();
    drop_.setSize(n);
    label nDrop = 0;

    #pragma omp parallel for schedule(static) reduction(+:nDrop)
    for (label i = 0; i < n; ++i)
    {
        const vector& ri = r[i];
        label d = 0;
        if
        (
            !std::isfinite(ri.x()) || !std::isfinite(ri.z())
         || ri.x() < xMin || ri.x() > xMax
         || ri.z() < zMin || ri.z() > zMax
        )
        {
            d = 1;
        }
        else if (polygons_.size())
        {
            const label regionI = region(ri);
            d = (regionI >= 0) ? 2 + regionI : 0;
        }
        drop_[i] = d;
        nDrop += (d != 0);
    }

    if (nDrop == 0)
    {
        return 0;
    }

    remove_.setSize(n);
    label nLeft = 0;
    labelList& nSunk = nSunkStep_;
    nSunk = 0;
    for (label i = 0; i < n; ++i)
    {
        const label d = drop_[i];
        remove_[i] = (d != 0);
        if (d == 1)
        {
            ++nLeft;
        }
        else if (d >= 2)
        {
            ++nSunk[d - 2];
        }
    }

    particles.remove(remove_);

    const scalar V = particles.volume();
    if (nLeft)
    {
        nLeft_ += nLeft;
        Info<< "Sink: " << nLeft << " particle(s) left the domain and were"
            << " removed (" << nLeft_ << " so far, " << nLeft_*V
            << " m2 of water per metre)" << endl;
    }
    forAll(nSunk, regionI)
    {
        if (nSunk[regionI])
        {
            nSunk_[regionI] += nSunk[regionI];
            Info<< "Sink " << names_[regionI] << ": " << nSunk[regionI]
                << " particle(s) removed (" << nSunk_[regionI]
                << " so far, " << nSunk_[regionI]*V
                << " m2 of water per metre)" << endl;
        }
    }

    return nDrop;
}


// ************************************************************************* //
