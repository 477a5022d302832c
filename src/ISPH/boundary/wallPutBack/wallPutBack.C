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

#include "wallPutBack.H"

namespace
{

// Back to gap on the fluid side of wall w (distance d), without velocity
// into it
inline void putBackAt
(
    Foam::vector& r,
    Foam::vector& U,
    const Foam::wallGeometry::segment& w,
    const Foam::scalar d,
    const Foam::scalar gap
)
{
    r += (gap - d)*w.n;
    const Foam::scalar Un = ((U - w.Uwall) & w.n);
    if (Un < 0)
    {
        U -= Un*w.n;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::wallPutBack::crossings
(
    const scalar dt,
    const scalar gap,
    const wallGeometry& walls,
    const vector& r0,
    vector& r,
    vector& U
)
{
    label n = 0;
    for (const wallGeometry::segment& s : walls.segments())
    {
        if (wallGeometry::shrunk(s))
        {
            continue;
        }

        // In the frame of the wall (moving bodies)
        const scalar dOld = wallGeometry::distance(s, r0 + dt*s.Uwall);
        const scalar dNew = wallGeometry::distance(s, r);
        if (dOld >= 0 && dNew < 0)
        {
            // Where the path crosses the wall line
            const scalar f = dOld/(dOld - dNew);
            const point x = r0 + f*(r - r0);
            const scalar ft = wallGeometry::foot(s, x);
            if (ft >= 0 && ft <= s.length)
            {
                putBackAt(r, U, s, dNew, gap);
                ++n;
                #pragma omp atomic
                ++wallHits_[s.wall];
            }
        }
    }
    return n;
}


Foam::label Foam::wallPutBack::corners
(
    const scalar gap,
    const scalar reach2,
    const wallGeometry& walls,
    vector& r,
    vector& U
)
{
    const UList<wallGeometry::segment>& segs = walls.segments();
    label n = 0;
    for (const wallGeometry::corner& c : walls.corners())
    {
        // (an inactive corner is bridged by the one before it: a
        // telescopic piece shrunk to nothing)
        if (!c.active || c.convex || magSqr(r - c.p) > reach2)
        {
            continue;
        }
        const wallGeometry::segment& A = segs[c.effA];
        const wallGeometry::segment& B = segs[c.effB];
        bool moved = false;
        for (label iter = 0; iter < 4; ++iter)
        {
            const scalar dA = wallGeometry::distance(A, r);
            const scalar dB = wallGeometry::distance(B, r);
            if (dA >= 0 && dB >= 0)
            {
                break;
            }
            putBackAt(r, U, (dA < dB) ? A : B, min(dA, dB), gap);
            moved = true;
        }
        if (moved)
        {
            ++n;
            #pragma omp atomic
            ++wallHits_[A.wall];
        }
    }
    return n;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::wallPutBack::apply
(
    const scalar dt,
    const scalar d0,
    const scalar reach,
    const wallGeometry& walls,
    const UList<vector>& r0,
    UList<vector>& r,
    UList<vector>& U
)
{
    const label n = r.size();
    const scalar gap = 0.05*d0;
    const scalar reach2 = sqr(reach);

    label nCorrected = 0;
    wallHits_.setSize(walls.names().size());
    wallHits_ = 0;

    #pragma omp parallel for schedule(static) reduction(+:nCorrected)
    for (label i = 0; i < n; ++i)
    {
        nCorrected += crossings(dt, gap, walls, r0[i], r[i], U[i]);
        nCorrected += corners(gap, reach2, walls, r[i], U[i]);
    }

    if (nCorrected)
    {
        Info<< "Wall: " << nCorrected
            << " particle(s) put back on the fluid side (";
        label nListed = 0;
        forAll(wallHits_, wallI)
        {
            if (wallHits_[wallI])
            {
                Info<< (nListed++ ? ", " : "") << walls.names()[wallI]
                    << ' ' << wallHits_[wallI];
            }
        }
        Info<< ')' << endl;
    }

    return nCorrected;
}


void Foam::wallPutBack::check
(
    const wallGeometry& walls,
    const UList<vector>& r,
    const scalar t
)
{
    label bad = -1;

    // Outside the walls' bounds is open air (over the flume, beyond the
    // end of a wall: splashes, water falling behind a dam), where the sink
    // takes what goes too far; behind a wall is only within them
    const boundBox& bb = walls.bounds();

    #pragma omp parallel for schedule(static) reduction(max:bad)
    for (label i = 0; i < r.size(); ++i)
    {
        const bool within =
            r[i].x() >= bb.min().x() && r[i].x() <= bb.max().x()
         && r[i].z() >= bb.min().z() && r[i].z() <= bb.max().z();
        if (within && !walls.inFluid(r[i]))
        {
            bad = max(bad, i);
        }
    }

    if (bad >= 0)
    {
        FatalErrorInFunction
            << "checkParticles: particle " << bad << " at " << r[bad]
            << " is behind a wall or inside a body at time "
            << t
            << " (nearest wall distance "
            << walls.nearestDistance(r[bad]) << " m)"
            << exit(FatalError);
    }
}


// ************************************************************************* //
