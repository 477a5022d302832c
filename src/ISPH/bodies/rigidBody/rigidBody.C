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

#include "rigidBody.H"
#include "subDictionaries.H"
#include "fluidRegions.H"
#include "MinMax.H"
#include "planar.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBody::rigidBody
(
    const word& name,
    const dictionary& dict,
    const vector&
)
:
    name_(name),
    points0_(dict.get<pointField>("points")),
    condition_
    (
        wallGeometry::wallConditionNames.getOrDefault
        (
            "condition",
            dict,
            wallGeometry::wallCondition::noSlip
        )
    ),
    area_(0),
    centroid0_(Zero),
    mass_(0),
    motion_(bodyMotion::New(requiredSubDict(dict, "motion"))),
    state_(),
    stopTravel_(GREAT),
    incline_(dict.getOrDefault<word>("incline", word::null)),
    wallI_(-1),
    seg0_(-1),
    upperSeg_(-1),
    lowerSeg_(-1),
    force_(Zero)
{
    if (points0_.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'points' of body " << name << " needs at least two"
            << " points, found " << points0_.size() << exit(FatalIOError);
    }
    for (point& p : points0_)
    {
        isph::makePlanar(p);
    }

    // Faces that cross (the closed polygon)
    {
        const label n = points0_.size();
        for (label k = 0; k < n; ++k)
        {
            const point& a = points0_[k];
            const point& b = points0_[(k + 1) % n];
            for (label m = k + 2; m < n; ++m)
            {
                if ((m + 1) % n == k) continue;     // adjacent (closing)
                if
                (
                    wallGeometry::segmentsCross
                    (
                        a, b, points0_[m], points0_[(m + 1) % n]
                    )
                )
                {
                    FatalIOErrorInFunction(dict)
                        << "Entry 'points' of body " << name
                        << " crosses itself: its faces " << k + 1
                        << " and " << m + 1 << " (the last closing the"
                        << " polygon) cross" << exit(FatalIOError);
                }
            }
        }
    }

    // Area and centroid of the closed polygon (shoelace)
    const label n = points0_.size();
    scalar A2 = 0;
    vector c(Zero);
    for (label i = 0; i < n; ++i)
    {
        const point& a = points0_[i];
        const point& b = points0_[(i + 1) % n];
        const scalar cr = a.x()*b.z() - b.x()*a.z();
        A2 += cr;
        c += cr*(a + b);
    }
    area_ = 0.5*mag(A2);
    if (area_ < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Body " << name << " has no area: its points, closed from the"
            << " last back to the first, must enclose the body"
            << exit(FatalIOError);
    }
    if (A2 > 0)
    {
        // Anticlockwise in the x-z plane (x to the right, z up): the fluid
        // would lie on the right of the faces, and the force would point
        // the wrong way
        FatalIOErrorInFunction(dict)
            << "Entry 'points' of body " << name << " runs anticlockwise"
            << " round the body (x to the right, z up): list the points so"
            << " that the fluid lies on the left of the faces, clockwise"
            << " round the body (for a slide: from its upper contact with"
            << " the incline to its lower one)" << exit(FatalIOError);
    }
    centroid0_ = c/(3*A2);

    if (dict.found("mass"))
    {
        mass_ = dict.getCheck<scalar>("mass", scalarMinMax::ge(VSMALL));
    }
    else
    {
        mass_ = area_*dict.getCheck<scalar>("density", scalarMinMax::ge(VSMALL));
    }

    // Stop
    const vector& d = motion_->direction();
    if (dict.found("stopTravel"))
    {
        stopTravel_ =
            dict.getCheck<scalar>("stopTravel", scalarMinMax::ge(0));
    }
    if (dict.found("stopLevel"))
    {
        if (d.z() > -SMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'stopLevel' of body " << name << ": its motion's"
                << " direction " << d << " does not go down, so the body"
                << " never reaches a level; use stopTravel"
                << exit(FatalIOError);
        }
        scalar zLow = GREAT;
        for (const point& p : points0_)
        {
            zLow = min(zLow, p.z());
        }
        const scalar level = dict.get<scalar>("stopLevel");
        if (level > zLow)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'stopLevel' " << level << " of body " << name
                << " lies above the body's lowest point (z = " << zLow
                << "): the body moves down to reach it" << exit(FatalIOError);
        }
        stopTravel_ = min(stopTravel_, (zLow - level)/(-d.z()));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::pointField Foam::rigidBody::polygon() const
{
    return points0_ + displacement();
}


Foam::wallGeometry::polyline Foam::rigidBody::polyline() const
{
    return wallGeometry::polyline{name_, polygon(), condition_};
}


Foam::Pair<Foam::point> Foam::rigidBody::contacts() const
{
    const vector D(displacement());
    return Pair<point>(points0_.first() + D, points0_.last() + D);
}


void Foam::rigidBody::attach(const wallGeometry& walls)
{
    wallI_ = walls.findWall(name_);
    const UList<wallGeometry::segment>& segs = walls.segments();

    seg0_ = -1;
    forAll(segs, segI)
    {
        if (segs[segI].wall == wallI_)
        {
            seg0_ = segI;
            break;
        }
    }

    if (incline_.size())
    {
        const label inclineI = walls.findWall(incline_);
        forAll(segs, segI)
        {
            if (segs[segI].wall == inclineI)
            {
                if (upperSeg_ < 0) upperSeg_ = segI;
                else lowerSeg_ = segI;
            }
        }
    }
}


void Foam::rigidBody::moveWalls(wallGeometry& walls) const
{
    const pointField pts(polygon());
    for (label k = 0; k + 1 < pts.size(); ++k)
    {
        walls.setSegment(seg0_ + k, pts[k], pts[k+1]);
    }

    if (upperSeg_ >= 0)
    {
        const wallGeometry::segment& up = walls.segments()[upperSeg_];
        const wallGeometry::segment& low = walls.segments()[lowerSeg_];
        walls.setSegment(upperSeg_, up.start, pts.first());
        walls.setSegment(lowerSeg_, pts.last(), low.end);
    }

    walls.updateCorners();

    const vector& d = motion_->direction();
    walls.setMotion(wallI_, state_.U*d, state_.a*d);
}


void Foam::rigidBody::setWallAcceleration
(
    wallGeometry& walls,
    const scalar a
) const
{
    const vector& d = motion_->direction();
    walls.setMotion(wallI_, state_.U*d, a*d);
}


bool Foam::rigidBody::checkStop()
{
    if (!state_.stopped && state_.s >= stopTravel_)
    {
        state_.s = stopTravel_;
        state_.U = 0;
        state_.a = 0;
        state_.stopped = true;
        return true;
    }
    return false;
}


bool Foam::rigidBody::inside(const point& r) const
{
    return fluidRegions::inside(polygon(), r);
}


// ************************************************************************* //
