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

#include "mirrorParticles.H"
#include "compressedRows.H"
#include "sizeWithHeadroom.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::mirrorParticles::mirrorVelocity
(
    const wallGeometry& walls,
    const label e,
    const point& rk,
    const vector& uk,
    const bool slip
)
{
    const label nSeg = walls.segments().size();
    const bool isSegment = (e < nSeg);

    const wallGeometry::corner* cPtr =
        isSegment ? nullptr : &walls.corners()[e - nSeg];

    const wallGeometry::segment& s =
        isSegment ? walls.segments()[e] : walls.segments()[cPtr->segA];

    const vector& Uw = s.Uwall;

    if
    (
        (!slip && s.condition == wallGeometry::wallCondition::noSlip)
     || (cPtr && !cPtr->convex)
    )
    {
        return 2*Uw - uk;
    }

    vector n = s.n;
    if (cPtr)
    {
        n = rk - cPtr->p;
        n /= max(mag(n), VSMALL);
    }

    return uk - 2*((uk - Uw) & n)*n;
}


template<class Visitor>
void Foam::mirrorParticles::forMirrors
(
    const wallGeometry& walls,
    const point& rk,
    const scalar support,
    Visitor&& f
)
{
    const UList<wallGeometry::segment>& segs = walls.segments();
    const UList<wallGeometry::corner>& corners = walls.corners();

    forAll(segs, segI)
    {
        const wallGeometry::segment& s = segs[segI];
        const scalar d = wallGeometry::distance(s, rk);
        // (a particle on the wall is its own image: none)
        if
        (
            d < support && d > 1e-6*support
         && walls.inSegmentRegion(s, rk)
        )
        {
            const point rm(rk - 2*d*s.n);
            const scalar w = walls.extensionWeight(s, rk, rm);
            if (w > 0)
            {
                f(segI, rm, w);
            }
        }
    }

    forAll(corners, cornerI)
    {
        const wallGeometry::corner& c = corners[cornerI];
        // (an obtuse concave corner has no images: see wallGeometry)
        if
        (
            c.active && !c.obtuse
         && magSqr(rk - c.p) < support*support
         && walls.inCornerRegion(c, rk)
        )
        {
            f(segs.size() + cornerI, 2*c.p - rk, scalar(1));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mirrorParticles::generate
(
    const wallGeometry& walls,
    const UList<vector>& r,
    const UList<vector>& U,
    const vector& g,
    const scalar rho,
    const scalar support
)
{
    const UList<wallGeometry::segment>& segs = walls.segments();
    const UList<wallGeometry::corner>& corners = walls.corners();

    buildCompressedRows
    (
        r.size(),
        offset_,
        [&](const label k, auto&& f)
        {
            forMirrors(walls, r[k], support, f);
        },
        [&](const label nMirror)
        {
            sizeWithHeadroom(position_, nMirror);
            sizeWithHeadroom(U_, nMirror);
            sizeWithHeadroom(Uslip_, nMirror);
            sizeWithHeadroom(pOffset_, nMirror);
            sizeWithHeadroom(source_, nMirror);
            sizeWithHeadroom(element_, nMirror);
            sizeWithHeadroom(weight_, nMirror);
        },
        [&]
        (
            const label k,
            const label m,
            const label e,
            const point& rm,
            const scalar w
        )
        {
            const point& rk = r[k];
            const wallGeometry::segment& s =
                (e < segs.size())
              ? segs[e]
              : segs[corners[e - segs.size()].segA];

            position_[m] = rm;
            U_[m] = mirrorVelocity(walls, e, rk, U[k], false);
            Uslip_[m] = mirrorVelocity(walls, e, rk, U[k], true);
            pOffset_[m] = rho*((g - s.aWall) & (rm - rk));
            source_[m] = k;
            element_[m] = e;
            weight_[m] = w;
        }
    );
}


void Foam::mirrorParticles::updateVelocity
(
    const wallGeometry& walls,
    const UList<vector>& rFluid,
    const UList<vector>& U
)
{
    const label nMirror = size();

    #pragma omp parallel for schedule(static)
    for (label m = 0; m < nMirror; ++m)
    {
        const label k = source_[m];
        U_[m] = mirrorVelocity(walls, element_[m], rFluid[k], U[k], false);
        Uslip_[m] = mirrorVelocity(walls, element_[m], rFluid[k], U[k], true);
    }
}


void Foam::mirrorParticles::updatePressureOffsets
(
    const wallGeometry& walls,
    const UList<vector>& rFluid,
    const vector& g,
    const scalar rho
)
{
    const UList<wallGeometry::segment>& segs = walls.segments();
    const UList<wallGeometry::corner>& corners = walls.corners();
    const label nMirror = size();

    #pragma omp parallel for schedule(static)
    for (label m = 0; m < nMirror; ++m)
    {
        const label e = element_[m];
        const wallGeometry::segment& s =
            (e < segs.size()) ? segs[e] : segs[corners[e - segs.size()].segA];
        pOffset_[m] = rho*((g - s.aWall) & (position_[m] - rFluid[source_[m]]));
    }
}


Foam::symmTensor Foam::mirrorParticles::reflect
(
    const wallGeometry& walls,
    const label m,
    const symmTensor& T
) const
{
    const label e = element_[m];
    if (e >= walls.segments().size())
    {
        return T;
    }

    const vector& n = walls.segments()[e].n;
    const tensor R(tensor::I - 2*(n*n));
    return symm(R & T & R.T());
}


// ************************************************************************* //
