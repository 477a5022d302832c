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

#include "wallGeometry.H"
#include "planar.H"
#include "mathematicalConstants.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::wallGeometry::wallCondition>
Foam::wallGeometry::wallConditionNames
({
    { wallCondition::noSlip, "noSlip" },
    { wallCondition::freeSlip, "freeSlip" },
});


namespace
{

// 2D cross product in the x-z plane
inline Foam::scalar cross2(const Foam::vector& a, const Foam::vector& b)
{
    return a.x()*b.z() - a.z()*b.x();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

bool Foam::wallGeometry::segmentsCross
(
    const point& a, const point& b,
    const point& c, const point& d
)
{
    const scalar d1 = cross2(b - a, c - a);
    const scalar d2 = cross2(b - a, d - a);
    const scalar d3 = cross2(d - c, a - c);
    const scalar d4 = cross2(d - c, b - c);

    return
        ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0))
     && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::wallGeometry::checkPolyline
(
    const dictionary& dict,
    const pointField& pts
)
{
    if (pts.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'points' of wall " << dict.dictName()
            << " needs at least two points, found " << pts.size()
            << exit(FatalIOError);
    }

    for (label i = 1; i < pts.size(); ++i)
    {
        if (mag(pts[i] - pts[i-1]) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'points' of wall " << dict.dictName()
                << " repeats point " << i << ' ' << pts[i]
                << exit(FatalIOError);
        }
    }

    const label nSeg = pts.size() - 1;
    for (label i = 0; i < nSeg; ++i)
    {
        for (label j = i + 2; j < nSeg; ++j)
        {
            if
            (
                segmentsCross(pts[i], pts[i+1], pts[j], pts[j+1])
            )
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'points' of wall " << dict.dictName()
                    << " crosses itself: segment " << i << " ("
                    << pts[i] << ' ' << pts[i+1] << ") and segment " << j
                    << " (" << pts[j] << ' ' << pts[j+1] << ')'
                    << exit(FatalIOError);
            }
        }
    }

    forAll(pts, i)
    {
        if (mag(pts[i].y()) > SMALL)
        {
            IOWarningInFunction(dict)
                << "Wall " << dict.dictName() << ": y component of point "
                << i << " is ignored (the solver is 2D in x-z)" << endl;
            break;
        }
    }
}


void Foam::wallGeometry::addCorner(const label a, const label b)
{
    const scalar turn = cross2(segments_[a].t, segments_[b].t);

    // Collinear joints need no corner element
    if (mag(turn) < 1e-9 && (segments_[a].t & segments_[b].t) > 0)
    {
        return;
    }

    corner c;
    c.p = segments_[b].start;
    c.segA = a;
    c.segB = b;
    c.effA = a;
    c.effB = b;
    c.active = true;
    corners_.append(c);
    setCornerType(corners_.size() - 1);
}


void Foam::wallGeometry::setCornerType(const label cornerI)
{
    corner& c = corners_[cornerI];
    if (!c.active)
    {
        return;
    }
    const segment& a = segments_[c.effA];
    const segment& b = segments_[c.effB];

    // Fluid on the left: a left turn wraps the fluid (concave corner)
    c.convex = (cross2(a.t, b.t) < 0);
    // Concave with a turn of at most 60 degrees: fluid angle from 120
    c.obtuse = !c.convex && (a.t & b.t) >= 0.5 - 1e-9;

    segments_[c.effA].convexEnd = c.convex;
    segments_[c.effB].convexStart = c.convex;
    // Both regions extend over the corner (see Description)
    segments_[c.effB].extendFrom = c.obtuse ? c.effA : -1;
    segments_[c.effA].extendTo = c.obtuse ? c.effB : -1;
}




void Foam::wallGeometry::joinPolylines(const UList<labelPair>& ends)
{
    // A corner where a polyline ends and another starts
    const scalar tol = 1e-9*max(bounds_.mag(), 1.0);
    forAll(ends, i)
    {
        const segment& last = segments_[ends[i].second()];
        forAll(ends, j)
        {
            if (i == j) continue;
            const segment& first = segments_[ends[j].first()];
            if (mag(last.end - first.start) < tol)
            {
                addCorner(ends[i].second(), ends[j].first());
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallGeometry::wallGeometry()
:
    names_(),
    segments_(),
    corners_(),
    bounds_()
{}


Foam::wallGeometry::wallGeometry
(
    const dictionary& wallsDict,
    const UList<polyline>& extra,
    const HashTable<Pair<point>>& splits
)
:
    wallGeometry()
{
    DynamicList<word> names;
    // First and last segment of each polyline, to join polylines end to end
    DynamicList<labelPair> ends;

    auto add = [&](const pointField& pts, const label wallI, const wallCondition cond)
    {
        const bool closed = (mag(pts.first() - pts.last()) < VSMALL);
        const label seg0 = segments_.size();
        addPolyline(pts, wallI, cond, closed);
        ends.append(labelPair(seg0, segments_.size() - 1));
    };

    for (const entry& e : wallsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wallsDict)
                << "Entry " << e.keyword() << " of 'walls' is not a"
                << " dictionary { points (...); condition ...; }"
                << exit(FatalIOError);
        }

        const dictionary& dict = e.dict();

        pointField pts(dict.get<pointField>("points"));
        checkPolyline(dict, pts);
        for (point& pt : pts)
        {
            isph::makePlanar(pt);
        }

        const wallCondition cond =
            wallConditionNames.getOrDefault
            (
                "condition",
                dict,
                wallCondition::noSlip
            );

        const auto split = splits.cfind(e.keyword());
        if (split.found())
        {
            // Telescopic wall: the pieces before and after a body
            if (pts.size() != 2)
            {
                FatalIOErrorInFunction(dict)
                    << "Wall " << e.keyword() << " is telescopic (a body"
                    << " slides on it): its 'points' must be the two end"
                    << " points of one straight segment, found "
                    << pts.size() << " points" << exit(FatalIOError);
            }
            add(pointField({pts[0], split().first()}), names.size(), cond);
            add(pointField({split().second(), pts[1]}), names.size(), cond);
        }
        else
        {
            add(pts, names.size(), cond);
        }
        names.append(e.keyword());
    }

    for (const polyline& pl : extra)
    {
        pointField pts(pl.points);
        for (point& pt : pts)
        {
            isph::makePlanar(pt);
        }
        add(pts, names.size(), pl.condition);
        names.append(pl.name);
    }

    joinPolylines(ends);

    names_.transfer(names);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallGeometry::addPolyline
(
    const pointField& pts,
    const label wallI,
    const wallCondition cond,
    const bool closed
)
{
    const label seg0 = segments_.size();

    for (label i = 0; i + 1 < pts.size(); ++i)
    {
        segment s{};
        s.convexStart = false;
        s.convexEnd = false;
        s.extendFrom = -1;
        s.extendTo = -1;
        s.wall = wallI;
        s.condition = cond;
        s.Uwall = Zero;
        s.aWall = Zero;
        segments_.append(s);
        setSegment(segments_.size() - 1, pts[i], pts[i+1]);

        bounds_.add(pts[i]);
        bounds_.add(pts[i+1]);
    }

    for (label i = seg0 + 1; i < segments_.size(); ++i)
    {
        addCorner(i - 1, i);
    }

    if (closed && segments_.size() - seg0 > 2)
    {
        addCorner(segments_.size() - 1, seg0);
    }
}


void Foam::wallGeometry::setSegment
(
    const label segI,
    const point& a,
    const point& b
)
{
    segment& s = segments_[segI];
    s.start = a;
    s.end = b;
    s.length = mag(b - a);
    s.t = (b - a)/max(s.length, VSMALL);
    // Left normal in x-z (x right, z up): rotate t by +90 degrees
    s.n = vector(-s.t.z(), 0, s.t.x());
}


void Foam::wallGeometry::setMotion
(
    const label wallI,
    const vector& U,
    const vector& a
)
{
    for (segment& s : segments_)
    {
        if (s.wall == wallI)
        {
            s.Uwall = U;
            s.aWall = a;
        }
    }
}


void Foam::wallGeometry::updateCorners()
{
    for (segment& s : segments_)
    {
        s.convexStart = false;
        s.convexEnd = false;
        s.extendFrom = -1;
        s.extendTo = -1;
    }
    for (corner& c : corners_)
    {
        c.p = segments_[c.segB].start;
        c.effA = c.segA;
        c.effB = c.segB;
        c.active = true;
    }
    // A segment shrunk to nothing between two corners (a telescopic piece
    // when the slide stops on the bed): the first corner joins the
    // segments on either side, the second one is dropped
    for (corner& c : corners_)
    {
        if (!c.active || !shrunk(segments_[c.effB])) continue;
        for (corner& c2 : corners_)
        {
            if (&c2 != &c && c2.active && c2.segA == c.effB)
            {
                c.effB = c2.segB;
                c2.active = false;
                break;
            }
        }
    }
    forAll(corners_, cornerI)
    {
        setCornerType(cornerI);
    }
}




Foam::scalar Foam::wallGeometry::extensionWeight
(
    const segment& s,
    const point& rk,
    const point& rm
) const
{
    const scalar f = foot(s, rk);
    label segA = -1, segB = -1;
    bool ofA = false;
    if (f < 0 && s.extendFrom >= 0)
    {
        segA = s.extendFrom;
        segB = label(&s - segments_.cdata());
    }
    else if (f > s.length && s.extendTo >= 0)
    {
        segA = label(&s - segments_.cdata());
        segB = s.extendTo;
        ofA = true;
    }
    else
    {
        return 1;
    }

    // Angles about the corner c from the ray along A, through the fluid
    // (the ray along B is at phi), to the solid (phi .. 2 pi)
    const point& c = segments_[segB].start;
    const vector a(-segments_[segA].t);
    const vector& b = segments_[segB].t;
    const scalar sgn = (cross2(a, b) >= 0) ? 1 : -1;
    auto angle = [&](const vector& u)
    {
        scalar psi = std::atan2(sgn*cross2(a, u), a & u);
        return (psi < 0) ? psi + constant::mathematical::twoPi : psi;
    };
    const scalar phi = angle(b);
    const scalar psi = angle(rm - c);

    // The A images of the extension lie in (2 pi - phi, 3 pi/2), the B
    // images in (phi + pi/2, 2 phi): blend where both lie
    const scalar lo = max(phi + constant::mathematical::piByTwo,
                          constant::mathematical::twoPi - phi);
    const scalar hi = min(2*phi, 1.5*constant::mathematical::pi);
    const scalar wA = min(max((psi - lo)/max(hi - lo, SMALL), 0), 1);
    return ofA ? wA : 1 - wA;
}


Foam::label Foam::wallGeometry::findWall(const word& name) const
{
    forAll(names_, i)
    {
        if (names_[i] == name) return i;
    }
    return -1;
}


Foam::label Foam::wallGeometry::addWall(const word& name)
{
    names_.append(name);
    return names_.size() - 1;
}


Foam::scalar Foam::wallGeometry::nearestDistance(const point& r) const
{
    scalar dMin = GREAT;
    for (const segment& s : segments_)
    {
        const scalar f = min(max(foot(s, r), 0), s.length);
        dMin = min(dMin, mag(r - (s.start + f*s.t)));
    }
    return dMin;
}


bool Foam::wallGeometry::inFluid(const point& r) const
{
    if (segments_.empty())
    {
        return true;
    }

    const scalar tol = 1e-9*max(bounds_.mag(), 1.0);
    if
    (
        r.x() < bounds_.min().x() - tol || r.x() > bounds_.max().x() + tol
     || r.z() < bounds_.min().z() - tol || r.z() > bounds_.max().z() + tol
    )
    {
        return false;
    }

    // Nearest segment and where its nearest point lies (a telescopic
    // piece shrunk to nothing has no direction: its neighbours, which end
    // where it lies, answer for it)
    label best = -1;
    scalar dMin = GREAT;
    scalar fBest = 0;
    forAll(segments_, segI)
    {
        const segment& s = segments_[segI];
        if (shrunk(s))
        {
            continue;
        }
        const scalar f = min(max(foot(s, r), 0), s.length);
        const scalar d = mag(r - (s.start + f*s.t));
        if (d < dMin - tol)
        {
            dMin = d;
            best = segI;
            fBest = f;
        }
    }

    if (best < 0)
    {
        return true;
    }

    const segment& s = segments_[best];
    const bool atStart = (fBest <= 0);
    const bool atEnd = (fBest >= s.length);

    if (atStart || atEnd)
    {
        for (const corner& c : corners_)
        {
            if
            (
                c.active
             && ((atEnd && c.effA == best) || (atStart && c.effB == best))
            )
            {
                const scalar da = distance(segments_[c.effA], r);
                const scalar db = distance(segments_[c.effB], r);
                const scalar eps = -tol;
                return
                    c.convex ? (da > eps || db > eps) : (da > eps && db > eps);
            }
        }
    }

    return distance(s, r) > -tol;
}


// ************************************************************************* //
