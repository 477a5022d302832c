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

#include "rigidBodies.H"
#include "fluidRegions.H"
#include "boundBox.H"
#include "Time.H"
#include "planar.H"

namespace Foam
{
    defineTypeNameAndDebug(rigidBodies, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBodies::rigidBodies
(
    const Time& runTime,
    const dictionary& dict,
    const vector& g
)
:
    regIOobject
    (
        IOobject
        (
            "bodyState",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    bodies_()
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry " << e.keyword() << " of 'bodies' is not a"
                << " dictionary" << exit(FatalIOError);
        }
        bodies_.append(new rigidBody(e.keyword(), e.dict(), g));
    }

    if (headerOk() && size())
    {
        const dictionary stateDict(readStream(typeName));
        close();
        for (rigidBody& b : bodies_)
        {
            const dictionary& d = stateDict.subDict(b.name());
            bodyMotion::state& st = b.state();
            st.s = d.get<scalar>("s");
            st.U = d.get<scalar>("U");
            st.a = d.get<scalar>("a");
            st.stopped = d.get<bool>("stopped");
            b.setForce(d.get<vector>("force"));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::rigidBodies::anyCoupled() const
{
    for (const rigidBody& b : bodies_)
    {
        if (b.motion().coupled()) return true;
    }
    return false;
}


void Foam::rigidBodies::check
(
    const dictionary& bodiesDict,
    const dictionary& wallsDict,
    const wallGeometry& walls
) const
{
    // The walls and their bounds as written (the telescopic pieces of an
    // incline follow its body)
    const wordList wallNames(wallsDict.toc());
    boundBox wallBounds;
    for (const entry& w : wallsDict)
    {
        if (w.isDict())
        {
            wallBounds.add(w.dict().get<pointField>("points"));
        }
    }
    const scalar tolB = 1e-9*max(mag(wallBounds.span()), scalar(1));

    forAll(bodies_, i)
    {
        const rigidBody& b = bodies_[i];
        const dictionary& dict = bodiesDict.subDict(b.name());

        if (wallsDict.found(b.name()))
        {
            FatalIOErrorInFunction(dict)
                << "Body " << b.name() << " has the name of a wall: walls"
                << " and bodies need names of their own"
                << exit(FatalIOError);
        }
        if (b.incline().size() && !wallNames.found(b.incline()))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'incline' of body " << b.name() << " names '"
                << b.incline() << "', which is not one of the walls "
                << wallNames << exit(FatalIOError);
        }

        // A slide's contacts (first and last points) on its incline's line
        if (b.incline().size())
        {
            // the incline as written (the walls follow the body)
            const pointField line
            (
                wallsDict.subDict(b.incline()).get<pointField>("points")
            );
            scalar span = 0, dFirst = GREAT, dLast = GREAT;
            const Pair<point> c(b.contacts());
            for (label k = 0; k + 1 < line.size(); ++k)
            {
                const vector t(line[k + 1] - line[k]);
                const scalar L = mag(t);
                if (L < VSMALL) continue;
                span = max(span, L);
                auto dist = [&](const point& p)
                {
                    const vector d(p - line[k]);
                    return mag(d.x()*t.z() - d.z()*t.x())/L;
                };
                dFirst = min(dFirst, dist(c.first()));
                dLast = min(dLast, dist(c.second()));
            }
            const scalar tol = 1e-6*max(span, scalar(1));
            if (dFirst > tol || dLast > tol)
            {
                FatalIOErrorInFunction(dict)
                    << "Body " << b.name() << ": its "
                    << (dFirst > tol ? "first" : "last") << " point "
                    << (dFirst > tol ? c.first() : c.second())
                    << " does not lie on its incline " << b.incline()
                    << " (off by " << max(dFirst, dLast) << " m): a slide's"
                    << " first and last points are its contacts with the"
                    << " incline" << exit(FatalIOError);
            }
        }

        // Inside the bounds of the walls; a stop level above their lowest
        // point
        for (const point& p : b.polygon())
        {
            if
            (
                p.x() < wallBounds.min().x() - tolB
             || p.x() > wallBounds.max().x() + tolB
             || p.z() < wallBounds.min().z() - tolB
             || p.z() > wallBounds.max().z() + tolB
            )
            {
                FatalIOErrorInFunction(dict)
                    << "Body " << b.name() << " lies outside the walls: its"
                    << " point " << p << " is outside their bounds "
                    << wallBounds.min() << " " << wallBounds.max()
                    << exit(FatalIOError);
            }
        }
        if (dict.found("stopLevel"))
        {
            const scalar level = dict.get<scalar>("stopLevel");
            if (level < wallBounds.min().z() - tolB)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'stopLevel' " << level << " of body "
                    << b.name() << " lies below the lowest wall (z = "
                    << wallBounds.min().z() << "): the body cannot reach it"
                    << exit(FatalIOError);
            }
        }

        // The body crossing a wall that is not a body
        const pointField P(b.polygon());
        const label nP = P.size();
        for (const wallGeometry::segment& seg : walls.segments())
        {
            const word& w = walls.names()[seg.wall];
            if (!wallNames.found(w)) continue;
            for (label k = 0; k < nP; ++k)
            {
                if
                (
                    wallGeometry::segmentsCross
                    (
                        P[k], P[(k + 1) % nP], seg.start, seg.end
                    )
                )
                {
                    FatalIOErrorInFunction(dict)
                        << "Body " << b.name() << " crosses wall " << w
                        << ": its face from " << P[k] << " to "
                        << P[(k + 1) % nP] << " cuts the wall's segment from "
                        << seg.start << " to " << seg.end
                        << exit(FatalIOError);
                }
            }
        }

        for (label j = 0; j < i; ++j)
        {
            const rigidBody& o = bodies_[j];
            if
            (
                b.incline().size() && b.incline() == o.incline()
             && b.motion().coupled() && o.motion().coupled()
            )
            {
                FatalIOErrorInFunction(dict)
                    << "Bodies " << o.name() << " and " << b.name()
                    << " are both coupled slides on incline " << b.incline()
                    << ": a telescopic incline carries one"
                    << exit(FatalIOError);
            }

            const pointField Q(o.polygon());
            bool overlap = false;
            for (const point& p : P)
            {
                overlap = overlap || fluidRegions::inside(Q, p);
            }
            for (const point& q : Q)
            {
                overlap = overlap || fluidRegions::inside(P, q);
            }
            forAll(P, k)
            {
                forAll(Q, m)
                {
                    overlap = overlap
                     || wallGeometry::segmentsCross
                        (
                            P[k], P[(k + 1) % P.size()],
                            Q[m], Q[(m + 1) % Q.size()]
                        );
                }
            }
            if (overlap)
            {
                FatalIOErrorInFunction(dict)
                    << "Bodies " << o.name() << " and " << b.name()
                    << " overlap" << exit(FatalIOError);
            }
        }
    }
}


Foam::List<Foam::wallGeometry::polyline> Foam::rigidBodies::polylines() const
{
    List<wallGeometry::polyline> result(size());
    forAll(bodies_, i)
    {
        result[i] = bodies_[i].polyline();
    }
    return result;
}


Foam::HashTable<Foam::Pair<Foam::point>> Foam::rigidBodies::splits() const
{
    HashTable<Pair<point>> result;
    for (const rigidBody& b : bodies_)
    {
        if (b.incline().size())
        {
            result.set(b.incline(), b.contacts());
        }
    }
    return result;
}


void Foam::rigidBodies::attach(wallGeometry& walls)
{
    for (rigidBody& b : bodies_)
    {
        b.attach(walls);
        b.moveWalls(walls);
    }
}


Foam::vector Foam::rigidBodies::pressureForce
(
    const label bodyI,
    const wallGeometry& walls,
    const cellList& cells,
    const UList<vector>& rFluid,
    const UList<scalar>& p,
    const mirrorParticles& mirrors,
    const UList<scalar>& pMirror,
    const SPHKernel& kernel,
    const scalar d0
) const
{
    const rigidBody& b = bodies_[bodyI];
    const label nFluid = rFluid.size();
    const UList<vector>& rMirror = mirrors.position();
    const UList<label>& element = mirrors.element();
    const scalar support = kernel.support();

    vector F(Zero);

    for (label k = 0; k < b.nSegments(); ++k)
    {
        const label segI = b.firstSegment() + k;
        const wallGeometry::segment& s = walls.segments()[segI];
        if (s.length < 1e-9) continue;

        const label nq = max(label(std::ceil(2*s.length/d0)), 1);
        const scalar dl = s.length/nq;

        for (label q = 0; q < nq; ++q)
        {
            const point xq = s.start + (q + 0.5)*dl*s.t;
            scalar sumW = 0, sumWp = 0;
            cells.forEachNear
            (
                xq,
                [&](const label j)
                {
                    point rj;
                    scalar pj;
                    scalar wj = 1;
                    if (j < nFluid)
                    {
                        rj = rFluid[j];
                        pj = p[j];
                        // fluid on the fluid side of this face only
                        if (wallGeometry::distance(s, rj) < 0) return;
                    }
                    else
                    {
                        if (element[j - nFluid] != segI) return;
                        rj = rMirror[j - nFluid];
                        pj = pMirror[j - nFluid];
                        wj = mirrors.weight()[j - nFluid];
                    }
                    const scalar r = mag(rj - xq);
                    if (r >= support) return;
                    const scalar w = wj*kernel.W(r);
                    sumW += w;
                    sumWp += w*pj;
                }
            );

            if (sumW > 0)
            {
                F -= (sumWp/sumW)*dl*s.n;
            }
        }
    }

    isph::makePlanar(F);
    return F;
}


bool Foam::rigidBodies::writeData(Ostream& os) const
{
    const auto oldPrecision = os.precision(17);
    for (const rigidBody& b : bodies_)
    {
        os.beginBlock(b.name());
        os.writeEntry("s", b.state().s);
        os.writeEntry("U", b.state().U);
        os.writeEntry("a", b.state().a);
        os.writeEntry("stopped", b.state().stopped);
        os.writeEntry("force", b.force());
        os.endBlock();
    }
    os.precision(oldPrecision);
    return os.good();
}


// ************************************************************************* //
