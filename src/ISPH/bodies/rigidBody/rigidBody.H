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
    Foam::rigidBody

Description
    A rigid body (a landslide block) in constant/geometryDict:

    \verbatim
    bodies
    {
        wedge
        {
            // The faces in contact with water, as a polyline with the
            // fluid on its left; for a slide, from its upper contact with
            // the incline to its lower one
            points      ((1.01 0 0.99) (1.51 0 0.99) (1.51 0 0.49));
            condition   noSlip;     // noSlip (default) | freeSlip
            mass        400;        // per unit width [kg/m]  (or density)
            incline     slope;      // optional: telescopic wall it slides on
            stopLevel   0;          // optional: it stops when its lowest
                                    // point gets here (moving downwards)
            stopTravel  1.2;        // optional: or when s gets here
            motion
            {
                type        coupledSlide;
                direction   (1 0 -1);
                friction    0;
            }
        }
    }
    \endverbatim

    The body's polygon is its polyline closed by the segment from its last
    point back to the first (for a slide: the face on the incline).
    "density" instead of "mass" gives mass = density x area.  The body
    moves by s along the direction of its motion.  With "incline", that wall
    (two points) is telescopic: it is split into the piece above the body
    and the piece below it, whose end points follow the body's first and
    last points, so that no fluid gets between body and incline.  The body
    stops (inelastically, for good) when its lowest point reaches stopLevel
    or when s reaches stopTravel.

SourceFiles
    rigidBody.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBody_H
#define rigidBody_H

#include "bodyMotion.H"
#include "wallGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class rigidBody Declaration
\*---------------------------------------------------------------------------*/

class rigidBody
{
    // Private Data

        word name_;

        //- Faces in contact with water at s = 0
        pointField points0_;

        wallGeometry::wallCondition condition_;

        scalar area_;
        point centroid0_;
        scalar mass_;

        autoPtr<bodyMotion> motion_;

        bodyMotion::state state_;

        //- Travel at which the body stops
        scalar stopTravel_;

        //- Telescopic incline (empty: none)
        word incline_;

        // Where the body lives in the wall geometry

            label wallI_;
            label seg0_;
            label upperSeg_;
            label lowerSeg_;

        //- Fluid force of the last step
        vector force_;


public:

    // Constructors

        //- Construct from the body's dictionary
        rigidBody(const word& name, const dictionary& dict, const vector& g);


    // Member Functions

        // Access

            const word& name() const
            {
                return name_;
            }

            const bodyMotion& motion() const
            {
                return motion_();
            }

            scalar mass() const
            {
                return mass_;
            }

            scalar area() const
            {
                return area_;
            }

            const bodyMotion::state& state() const
            {
                return state_;
            }

            bodyMotion::state& state()
            {
                return state_;
            }

            const word& incline() const
            {
                return incline_;
            }

            const vector& force() const
            {
                return force_;
            }

            void setForce(const vector& F)
            {
                force_ = F;
            }

            //- Displacement vector
            vector displacement() const
            {
                return state_.s*motion_->direction();
            }

            //- Reference point (the centroid) now
            point centroid() const
            {
                return centroid0_ + displacement();
            }

            //- Closed polygon now
            pointField polygon() const;

            //- Indices of the body's segments in the wall geometry
            label firstSegment() const
            {
                return seg0_;
            }

            label nSegments() const
            {
                return points0_.size() - 1;
            }


        // Geometry set-up

            //- The faces as a polyline for wallGeometry
            wallGeometry::polyline polyline() const;

            //- Upper and lower contact points with the incline now
            Pair<point> contacts() const;

            //- Find the body and incline segments after wallGeometry is built
            void attach(const wallGeometry& walls);

            //- Put the body's faces and the incline pieces where the body is,
            //  with its velocity and acceleration
            void moveWalls(wallGeometry& walls) const;

            //- Set the acceleration seen by the walls (PPE trial values)
            void setWallAcceleration(wallGeometry& walls, const scalar a) const;


        // Motion

            //- Stop the body when it has reached its stop; true when it did
            bool checkStop();

            //- True when r lies inside the body's polygon
            bool inside(const point& r) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
