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
    Foam::mirrorParticles

Description
    Mirror particles (Cummins & Rudman 1999; X. Liu et al. 2014; seed paper
    section 2.3.1), generated anew every step from the fluid particles
    within the kernel support of a wall element (wallGeometry):

    - across a segment s: r_m = r_k - 2 d n, d = (r_k - r_s).n;
    - through a corner c (concave or convex): r_m = 2 r_c - r_k.

    Velocity rules, with U_w the wall velocity:
    - no-slip: u_m = 2 U_w - u_k (relative velocity reversed);
    - free-slip: u_m = u_k - 2 ((u_k - U_w).n) n (normal part reversed);
      at a concave corner both parts are reversed (two reflections), at a
      convex corner n points from the corner to the fluid particle.
    U() follows the wall's condition and serves the viscous and turbulent
    stresses; Uslip() always follows the free-slip rule and serves the
    velocity divergence of the PPE: the continuation of the velocity field
    across a wall that keeps div u continuous has an odd normal and an even
    tangential part, whatever the wall's shear condition (with the no-slip
    images the divergence next to a wall loses the tangential stretching,
    and a dam-break front runs too fast).

    Pressure (Neumann condition dp/dn = rho (g - a_w).n): a mirror's
    pressure is not an unknown but its source particle's pressure plus
    the hydrostatic-type correction

        p_m = p_k + rho (g - a_w).(r_m - r_k),

    stored here as pOffset.  In the PPE the mirror's coefficient goes into
    the column of its source particle.

    A mirror is a neighbour of fluid particle i only when i sees the images
    of the mirror's element (wallGeometry::seesImages), so that the space
    behind the walls is covered once at concave corners of any angle and
    at convex corners.

    Limits: 2D (x-z); a mirror is generated only from a fluid particle
    within the kernel support of the wall element.

    The mirrors are stored in fluid order (those of fluid particle k
    before those of k + 1, built by buildCompressedRows), so the set is
    deterministic whatever the number of threads.

SourceFiles
    mirrorParticles.C

\*---------------------------------------------------------------------------*/

#ifndef mirrorParticles_H
#define mirrorParticles_H

#include "wallGeometry.H"
#include "DynamicField.H"
#include "symmTensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class mirrorParticles Declaration
\*---------------------------------------------------------------------------*/

class mirrorParticles
{
    // Private Data

        DynamicField<vector> position_;
        DynamicField<vector> U_;
        DynamicField<vector> Uslip_;
        DynamicField<scalar> pOffset_;
        DynamicList<label> source_;
        DynamicList<label> element_;
        //- Volume weight (1 but behind obtuse corners: wallGeometry)
        DynamicField<scalar> weight_;

        //- Per fluid particle: number of mirrors, then offsets (scratch)
        DynamicList<label> offset_;


    // Private Member Functions

        //- Velocity of a mirror of element e from its source state
        static vector mirrorVelocity
        (
            const wallGeometry& walls,
            const label e,
            const point& rk,
            const vector& uk,
            const bool slip
        );

        //- Visit the mirrors of fluid particle k: f(element, r_m, weight)
        template<class Visitor>
        static void forMirrors
        (
            const wallGeometry& walls,
            const point& rk,
            const scalar support,
            Visitor&& f
        );


public:

    // Constructors

        //- Construct empty
        mirrorParticles() = default;


    // Member Functions

        //- Generate the mirrors of fluid particles r (velocities U) within
        //  support of the walls, for gravity g and density rho
        void generate
        (
            const wallGeometry& walls,
            const UList<vector>& r,
            const UList<vector>& U,
            const vector& g,
            const scalar rho,
            const scalar support
        );

        //- Recompute the pressure offsets for the walls' current
        //  accelerations (trial accelerations of coupled bodies)
        void updatePressureOffsets
        (
            const wallGeometry& walls,
            const UList<vector>& rFluid,
            const vector& g,
            const scalar rho
        );

        //- Recompute mirror velocities from source velocities U (u*)
        void updateVelocity
        (
            const wallGeometry& walls,
            const UList<vector>& rFluid,
            const UList<vector>& U
        );

        label size() const
        {
            return position_.size();
        }

        const UList<vector>& position() const
        {
            return position_;
        }

        const UList<vector>& U() const
        {
            return U_;
        }

        const UList<vector>& Uslip() const
        {
            return Uslip_;
        }

        const UList<label>& source() const
        {
            return source_;
        }

        const UList<label>& element() const
        {
            return element_;
        }

        //- Volume weights of the mirrors (wallGeometry: obtuse corners)
        const UList<scalar>& weight() const
        {
            return weight_;
        }

        const UList<scalar>& pOffset() const
        {
            return pOffset_;
        }

        //- Pressure of mirror m given the fluid pressures
        scalar p(const label m, const UList<scalar>& pFluid) const
        {
            return pFluid[source_[m]] + pOffset_[m];
        }

        //- Reflection applied to a tensor of the source (SPS stress):
        //  R T R^T with R = I - 2 n n at a segment, T itself at a corner
        symmTensor reflect
        (
            const wallGeometry& walls,
            const label m,
            const symmTensor& T
        ) const;

        //- True when fluid particle at r sees the mirrors of element e
        static bool visible
        (
            const wallGeometry& walls,
            const label e,
            const point& r
        )
        {
            return walls.seesImages(e, r);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
