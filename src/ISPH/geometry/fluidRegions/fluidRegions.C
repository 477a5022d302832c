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

#include "fluidRegions.H"
#include "IFstream.H"
#include <unordered_map>
#include <cstdint>
#include "boundBox.H"
#include "DynamicList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fluidRegions::inside(const UList<point>& polygon, const point& p)
{
    bool in = false;
    const label n = polygon.size();
    for (label i = 0, j = n - 1; i < n; j = i++)
    {
        const point& a = polygon[i];
        const point& b = polygon[j];
        if
        (
            ((a.z() > p.z()) != (b.z() > p.z()))
         && (p.x() < (b.x() - a.x())*(p.z() - a.z())/(b.z() - a.z()) + a.x())
        )
        {
            in = !in;
        }
    }
    return in;
}


Foam::scalar Foam::fluidRegions::boundaryDistance
(
    const UList<point>& polygon,
    const point& p
)
{
    scalar dMin = GREAT;
    const label n = polygon.size();
    for (label i = 0; i < n; ++i)
    {
        const point& a = polygon[i];
        const vector ab(polygon[(i + 1) % n] - a);
        const scalar L2 = magSqr(ab);
        const scalar f = (L2 > 0) ? min(max(((p - a) & ab)/L2, 0), 1) : 0;
        dMin = min(dMin, mag(p - (a + f*ab)));
    }
    return dMin;
}


void Foam::fluidRegions::boxCorners
(
    const dictionary& dict,
    point& lo,
    point& hi
)
{
    lo = dict.get<point>("min");
    hi = dict.get<point>("max");
    if (hi.x() <= lo.x() || hi.z() <= lo.z())
    {
        FatalIOErrorInFunction(dict)
            << "Region " << dict.dictName() << ": 'max' " << hi
            << " must exceed 'min' " << lo << " in x and z"
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::fluidRegions::latticeBound
(
    const dictionary& dict,
    const scalar d0
)
{
    const word regionType(dict.getOrDefault<word>("type", word::null));
    boundBox bb;
    if (regionType == "box")
    {
        point lo, hi;
        boxCorners(dict, lo, hi);
        bb = boundBox(lo, hi);
    }
    else if (regionType == "polygon")
    {
        bb = boundBox(dict.get<pointField>("points"));
    }
    else
    {
        return 0;   // refused when the region is made
    }
    return (bb.span().x()/d0 + 2)*(bb.span().z()/d0 + 2);
}


void Foam::fluidRegions::checkMemory
(
    const dictionary& fluidDict,
    const scalar d0
)
{
    scalar n = 0;
    for (const entry& e : fluidDict)
    {
        if (e.isDict())
        {
            n += latticeBound(e.dict(), d0);
        }
    }

    // MemAvailable of /proc/meminfo [kB]; no check where it is not there
    IFstream is("/proc/meminfo");
    scalar availableMB = -1;
    string line;
    while (is.good() && is.getLine(line))
    {
        if (line.find("MemAvailable:") == 0)
        {
            availableMB = std::atof(line.substr(13).c_str())/1024;
            break;
        }
    }
    const scalar neededMB = n*bytesPerParticle/(1024*1024);
    if (availableMB > 0 && neededMB > availableMB)
    {
        const scalar d0Fit = d0*std::sqrt(neededMB/availableMB);
        FatalIOErrorInFunction(fluidDict)
            << "Entry 'd0' " << d0 << " fills the fluid regions with up to "
            << n << " particles, which need about " << neededMB << " MB ("
            << bytesPerParticle/1024 << " KB a particle); "
            << availableMB << " MB of memory are available.  A d0 of at"
            << " least " << d0Fit << " fits" << exit(FatalIOError);
    }
}


Foam::scalar Foam::fluidRegions::regionArea(const dictionary& dict)
{
    if (dict.get<word>("type") == "box")
    {
        point lo, hi;
        boxCorners(dict, lo, hi);
        return (hi.x() - lo.x())*(hi.z() - lo.z());
    }

    const pointField poly(dict.get<pointField>("points"));
    scalar twiceArea = 0;
    forAll(poly, i)
    {
        const point& a = poly[i];
        const point& b = poly[(i + 1) % poly.size()];
        twiceArea += a.x()*b.z() - b.x()*a.z();
    }
    return 0.5*mag(twiceArea);
}


void Foam::fluidRegions::boxPoints
(
    const dictionary& dict,
    const scalar d0,
    DynamicList<point>& pts
)
{
    point lo, hi;
    boxCorners(dict, lo, hi);
    const label nx = label(std::round((hi.x() - lo.x())/d0));
    const label nz = label(std::round((hi.z() - lo.z())/d0));
    for (label k = 0; k < nz; ++k)
    {
        for (label i = 0; i < nx; ++i)
        {
            pts.append
            (
                point(lo.x() + (i + 0.5)*d0, 0, lo.z() + (k + 0.5)*d0)
            );
        }
    }
}


void Foam::fluidRegions::polygonPoints
(
    const dictionary& dict,
    const scalar d0,
    DynamicList<point>& pts
)
{
    const pointField poly(dict.get<pointField>("points"));
    if (poly.size() < 3)
    {
        FatalIOErrorInFunction(dict)
            << "Region " << dict.dictName() << ": 'points' needs at"
            << " least three points, found " << poly.size()
            << exit(FatalIOError);
    }
    const point origin(dict.getOrDefault<point>("origin", Zero));
    boundBox bb(poly);
    const label i0 = label(std::floor((bb.min().x() - origin.x())/d0)) - 1;
    const label i1 = label(std::ceil((bb.max().x() - origin.x())/d0)) + 1;
    const label k0 = label(std::floor((bb.min().z() - origin.z())/d0)) - 1;
    const label k1 = label(std::ceil((bb.max().z() - origin.z())/d0)) + 1;
    for (label k = k0; k <= k1; ++k)
    {
        for (label i = i0; i <= i1; ++i)
        {
            const point p
            (
                origin.x() + (i + 0.5)*d0,
                0,
                origin.z() + (k + 0.5)*d0
            );
            if (inside(poly, p))
            {
                pts.append(p);
            }
        }
    }
}


void Foam::fluidRegions::keepFluidPoints
(
    const dictionary& dict,
    const label n0,
    const scalar d0,
    const wallGeometry& walls,
    const UList<pointField>& exclude,
    DynamicList<point>& pts
)
{
    // Leave out the points inside bodies
    label nKept = n0;
    for (label i = n0; i < pts.size(); ++i)
    {
        bool inBody = false;
        for (const pointField& poly : exclude)
        {
            inBody =
                inBody || inside(poly, pts[i])
             || boundaryDistance(poly, pts[i]) < 0.25*d0;
        }
        // A lattice point next to a wall (closer than d0/4, but not on
        // it) is no particle.  Points on a wall that crosses the
        // lattice diagonally are kept: with the mirror images of the
        // others (lattice points again) the lattice is then complete
        // across the wall; without them a layer would be missing there
        const scalar dw = walls.nearestDistance(pts[i]);
        const bool onWall = (dw > 1e-6*d0 && dw < 0.25*d0);
        if (!inBody && !onWall)
        {
            pts[nKept++] = pts[i];
        }
    }
    pts.setSize(nKept);

    for (label i = n0; i < pts.size(); ++i)
    {
        if (!walls.inFluid(pts[i]))
        {
            FatalIOErrorInFunction(dict)
                << "Region " << dict.dictName() << " lies outside the"
                << " walls: particle " << pts[i] << " is not on the"
                << " fluid side of the walls " << walls.names()
                << " (walls bound " << walls.bounds() << ')'
                << exit(FatalIOError);
        }
    }
}


Foam::pointField Foam::fluidRegions::generate
(
    const dictionary& fluidDict,
    const scalar d0,
    const wallGeometry& walls,
    const UList<pointField>& exclude
)
{
    checkMemory(fluidDict, d0);

    DynamicList<point> pts;
    DynamicList<label> regionStart;
    DynamicList<const dictionary*> regionDicts;

    for (const entry& e : fluidDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(fluidDict)
                << "Entry " << e.keyword() << " of 'fluid' is not a"
                << " dictionary { type box|polygon; ... }"
                << exit(FatalIOError);
        }

        const dictionary& dict = e.dict();
        const word regionType(dict.get<word>("type"));
        const label n0 = pts.size();

        if (regionType == "box")
        {
            boxPoints(dict, d0, pts);
        }
        else if (regionType == "polygon")
        {
            polygonPoints(dict, d0, pts);
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Unknown fluid region type '" << regionType
                << "' in entry 'type'; valid types: 2(box polygon)"
                << exit(FatalIOError);
        }

        if (pts.size() == n0)
        {
            FatalIOErrorInFunction(dict)
                << "Region " << dict.dictName() << " holds no lattice point"
                << " of spacing d0 = " << d0 << exit(FatalIOError);
        }

        keepFluidPoints(dict, n0, d0, walls, exclude, pts);

        // The water the lattice holds against the region's area: a level
        // between lattice rows is rounded to one (by up to d0/2)
        const label nRegion = pts.size() - n0;
        const scalar area = regionArea(dict);
        Info<< "Fluid region " << dict.dictName() << ": " << nRegion
            << " particles hold " << nRegion*d0*d0 << " m2 per metre of"
            << " width, "
            << 0.01*std::round(1e4*(nRegion*d0*d0/max(area, VSMALL) - 1))
            << " % against the " << area << " m2 of its " << regionType
            << " (less any body inside it)" << endl;

        regionStart.append(n0);
        regionDicts.append(&dict);
    }

    // Regions that overlap: two particles in one square of side d0/2
    regionStart.append(pts.size());
    std::unordered_map<int64_t, label> taken;
    taken.reserve(pts.size());
    for (label r = 0; r + 1 < regionStart.size(); ++r)
    {
        for (label i = regionStart[r]; i < regionStart[r + 1]; ++i)
        {
            const int64_t ix = int64_t(std::floor(2*pts[i].x()/d0));
            const int64_t iz = int64_t(std::floor(2*pts[i].z()/d0));
            const auto ins = taken.emplace((ix << 32) ^ (iz & 0xffffffff), r);
            if (!ins.second)
            {
                FatalIOErrorInFunction(*regionDicts[r])
                    << "Region " << regionDicts[r]->dictName()
                    << " overlaps region "
                    << regionDicts[ins.first->second]->dictName()
                    << ": both put a particle at " << pts[i]
                    << " (closer than d0/2)" << exit(FatalIOError);
            }
        }
    }

    pointField result;
    result.transfer(pts);
    return result;
}


// ************************************************************************* //
