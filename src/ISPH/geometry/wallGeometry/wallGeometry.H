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
-------------------------------------------------------------------------------
Class
    Foam::wallGeometry

Description
    Named polygonal walls in the x-z plane, read from the "walls"
    sub-dictionary of constant/geometryDict:

    \verbatim
    walls
    {
        tank
        {
            points      ((0 0 0.6) (0 0 0) (1.6 0 0) (1.6 0 0.6));
            condition   noSlip;     // noSlip | freeSlip
        }
    }
    \endverbatim

    Walking along a polyline from its first to its last point, the fluid is
    on the left (for x to the right and z up: list a tank counter-clockwise).

    The walls are split into elements that generate mirror particles:
    - segments, with unit tangent t and unit normal n into the fluid;
    - corners where two segments meet (inside a polyline, where a polyline
      closes on itself, or where one polyline ends at the start of
      another).  A corner is concave when the fluid angle is below 180
      degrees (a flume bed meeting its end wall) and convex above (a dam
      crest, the corners of a slide).

    Element regions (which fluid particle uses which element):
    - segment s: the perpendicular foot of the particle lies on s and the
      particle is on the fluid side;
    - concave corner: the feet on both adjacent segments lie on them;
    - convex corner: the feet on both adjacent segments lie off them,
      beyond the corner.
    These regions make the fluid plus its mirror images cover the kernel
    support of a particle once, at flat walls and at 90 degree concave and
    convex corners (tests/unit/Test-mirrors).

    Obtuse concave corners (fluid angle phi from 120 to 180 degrees: the
    toe of an incline, the corners a slide makes with its incline) have no
    corner element.  There the point images of a corner element fold the
    fluid onto itself: a particle on the normal of a segment through the
    corner has its segment image and its corner image on top of each other,
    and a particle that steps across that normal loses both, so its number
    density jumps and it sinks into the corner.  Instead the regions of
    both segments are extended beyond the corner, over the whole fluid
    wedge, so that every particle keeps its images as it moves.  The two
    extended image sets overlap behind the corner; there each image gets a
    weight (mirrorParticles::weight) that goes linearly with the image's
    angle about the corner from 1 where only its own segment's images lie
    to 0 where only the other's do, so the weights sum to one and the
    images still cover the space behind the walls once.  Weights scale the
    image's volume in every SPH sum (neighbourList).  Below 120 degrees the
    extended sets leave a gap, and the corner element is kept.

    Bad input (a polyline of fewer than two points, a repeated point, a
    polyline that crosses itself, an unknown condition) is a FatalIOError
    naming the wall's dictionary and line.

SourceFiles
    wallGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef wallGeometry_H
#define wallGeometry_H

#include "dictionary.H"
#include "vectorField.H"
#include "boundBox.H"
#include "Enum.H"
#include "DynamicList.H"
#include "HashTable.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class wallGeometry Declaration
\*---------------------------------------------------------------------------*/

class wallGeometry
{
public:

    // Public Data Types

        //- Velocity condition at a wall
        enum class wallCondition
        {
            noSlip,
            freeSlip
        };

        static const Enum<wallCondition> wallConditionNames;

        //- A straight piece of wall
        struct segment
        {
            point start;
            point end;
            vector t;           //!< unit tangent start -> end
            vector n;           //!< unit normal into the fluid
            scalar length;
            label wall;         //!< index of the named wall
            wallCondition condition;
            vector Uwall;       //!< wall velocity (rigid translation)
            vector aWall;       //!< wall acceleration
            bool convexStart;   //!< a convex corner at its start
            bool convexEnd;     //!< a convex corner at its end
            //- Region extended before the start (obtuse concave corner):
            //  the segment that ends there, or -1
            label extendFrom;
            //- Region extended after the end: the segment that starts
            //  there, or -1
            label extendTo;
        };

        //- A named polyline given in code (a body's faces)
        struct polyline
        {
            word name;
            pointField points;
            wallCondition condition;
        };

        //- Where two segments meet: segA ends here, segB starts here
        struct corner
        {
            point p;
            label segA;
            label segB;
            bool convex;
            bool obtuse;        //!< concave, fluid angle from 120 degrees
            //- The segments the corner joins: segA and segB, or across a
            //  telescopic piece shrunk to nothing (a slide stopped with its
            //  front on the bed) the segments beyond it
            label effA;
            label effB;
            bool active;        //!< false: bridged by the corner before
        };


private:

    // Private Data

        //- Wall names, in the order of the dictionary
        wordList names_;

        //- All segments
        DynamicList<segment> segments_;

        //- All corners (collinear joints are not corners)
        DynamicList<corner> corners_;

        //- Bounds of all wall points
        boundBox bounds_;


    // Private Member Functions

        //- Corners where a polyline (first, last segment) ends and
        //  another starts
        void joinPolylines(const UList<labelPair>& ends);

        //- Add the corner between segments a and b when they turn
        void addCorner(const label a, const label b);

        //- Convex, concave or obtuse, and the segment flags that follow
        void setCornerType(const label cornerI);

        //- Check one polyline; FatalIOError on bad input
        static void checkPolyline
        (
            const dictionary& dict,
            const pointField& pts
        );


public:

    // Constructors

        //- Construct empty (no walls)
        wallGeometry();

        //- Construct from the "walls" dictionary, with extra polylines
        //  (the faces of moving bodies) and telescopic walls split around
        //  the bodies: a two-point wall named in splits becomes the pieces
        //  [p0, A] and [B, p1] for the pair (A, B)
        explicit wallGeometry
        (
            const dictionary& wallsDict,
            const UList<polyline>& extra = UList<polyline>(),
            const HashTable<Pair<point>>& splits = HashTable<Pair<point>>()
        );


    // Member Functions

        // Access

            const wordList& names() const
            {
                return names_;
            }

            const UList<segment>& segments() const
            {
                return segments_;
            }

            const UList<corner>& corners() const
            {
                return corners_;
            }

            const boundBox& bounds() const
            {
                return bounds_;
            }


        // Edit

            //- Append a polyline as wall wallI (used by moving bodies)
            void addPolyline
            (
                const pointField& pts,
                const label wallI,
                const wallCondition cond,
                const bool closed
            );

            //- Move the end points of a segment (telescopic boundaries)
            void setSegment(const label segI, const point& a, const point& b);

            //- Set the rigid motion of the segments of wall wallI
            void setMotion(const label wallI, const vector& U, const vector& a);

            //- Refresh the corners (position, convexity) after segments moved
            void updateCorners();

            //- Index of the named wall (-1 when absent)
            label findWall(const word& name) const;

            //- Append a named wall (a moving body) and return its index
            label addWall(const word& name);


        //- Segments [a, b] and [c, d] cross in x-z (a proper crossing:
        //  touching or collinear ones do not)
        static bool segmentsCross
        (
            const point& a, const point& b,
            const point& c, const point& d
        );

        // Geometry queries (inline, used in the hot loops)

            //- A segment shrunk to nothing (a telescopic piece when a
            //  slide stops with its front on the bed): it has only a
            //  round-off direction and is no wall
            static bool shrunk(const segment& s)
            {
                return s.length <= 1e-9;
            }

            //- Foot parameter of r on segment s, in [0, length] on it
            static scalar foot(const segment& s, const point& r)
            {
                return ((r - s.start) & s.t);
            }

            //- Signed distance of r from the line of s (> 0 fluid side)
            static scalar distance(const segment& s, const point& r)
            {
                return ((r - s.start) & s.n);
            }

            //- True when r is in the region of segment s (see Description)
            bool inSegmentRegion(const segment& s, const point& r) const
            {
                // (a telescopic piece may shrink to nothing)
                if (shrunk(s) || distance(s, r) < -1e-9)
                {
                    return false;
                }
                const scalar f = foot(s, r);
                if (f >= -1e-9 && f <= s.length + 1e-9)
                {
                    return true;
                }
                // Beyond an end: only past an obtuse concave corner whose
                // region is given to s, on the fluid side of the other
                // segment of that corner and within it
                const label other = (f < 0) ? s.extendFrom : s.extendTo;
                if (other < 0)
                {
                    return false;
                }
                const segment& o = segments_[other];
                const scalar fo = foot(o, r);
                return
                    distance(o, r) >= -1e-9
                 && fo >= -1e-9 && fo <= o.length + 1e-9;
            }

            //- Weight of the image rm of segment s where its region is
            //  extended beyond an obtuse corner (1 elsewhere): rk is the
            //  source (see Description)
            scalar extensionWeight
            (
                const segment& s,
                const point& rk,
                const point& rm
            ) const;

            //- True when r is in the region of corner c
            bool inCornerRegion(const corner& c, const point& r) const
            {
                const segment& a = segments_[c.effA];
                const segment& b = segments_[c.effB];
                const scalar fa = foot(a, r);
                const scalar fb = foot(b, r);
                // Strict, with a margin against round-off: a particle on the
                // normal of a segment through the corner has its image from
                // that segment already (inSegmentRegion takes the boundary)
                const scalar eps = 1e-9;
                if (c.convex)
                {
                    return fa > a.length + eps && fb < -eps;
                }
                return
                    fa > eps && fa < a.length - eps
                 && fb > eps && fb < b.length - eps;
            }

            //- True when a fluid particle at r sees the mirror images of
            //  element e (segments first, then corners): the images of a
            //  segment from its fluid side, unless r lies beyond one of its
            //  ends that is a convex corner; of a concave corner from the
            //  fluid side of both its segments; of a convex corner from its
            //  region.  The images of a concave corner and of its two
            //  segments then cover the space behind them once, whatever
            //  the angle; around a convex corner each particle sees one
            //  set of images.
            bool seesImages(const label e, const point& r) const
            {
                const label nSeg = segments_.size();
                if (e < nSeg)
                {
                    const segment& s = segments_[e];
                    if (shrunk(s) || distance(s, r) < -1e-9)
                    {
                        return false;
                    }
                    const scalar f = foot(s, r);
                    return
                        !(f < 0 && s.convexStart)
                     && !(f > s.length && s.convexEnd);
                }
                const corner& c = corners_[e - nSeg];
                if (c.convex)
                {
                    return inCornerRegion(c, r);
                }
                return
                    distance(segments_[c.effA], r) >= -1e-9
                 && distance(segments_[c.effB], r) >= -1e-9;
            }

            //- True when r lies on the fluid side of the nearest wall and
            //  inside the bounds of the walls (used to check fluid regions)
            bool inFluid(const point& r) const;

            //- Distance from r to the nearest wall point
            scalar nearestDistance(const point& r) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
