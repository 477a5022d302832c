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

#include "rigidPolygon.H"
#include "fvMatrices.H"
#include "volFields.H"
#include "IFstream.H"
#include "stringOps.H"
#include "Tuple2.H"
#include "Vector2D.H"
#include "MinMax.H"
#include <algorithm>
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(rigidPolygon, 0);
    addToRunTimeSelectionTable(option, rigidPolygon, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::fv::rigidPolygon::displacement(const scalar t) const
{
    const label n = times_.size();
    if (t <= times_[0])
    {
        return displacements_[0];
    }
    if (t >= times_[n - 1])
    {
        return displacements_[n - 1];
    }
    label hi = label
    (
        std::upper_bound(times_.cbegin(), times_.cend(), t) - times_.cbegin()
    );
    const label lo = hi - 1;
    const scalar f = (t - times_[lo])/(times_[hi] - times_[lo]);
    return (1 - f)*displacements_[lo] + f*displacements_[hi];
}


Foam::scalar Foam::fv::rigidPolygon::clippedArea
(
    const List<vector2D>& poly,
    const List<vector2D>& clip
)
{
    // Sutherland-Hodgman: keep the part left of each edge of clip
    DynamicList<vector2D> cur(poly), next;
    const label nc = clip.size();
    for (label e = 0; e < nc && cur.size(); ++e)
    {
        const vector2D& a = clip[e];
        const vector2D& b = clip[(e + 1) % nc];
        auto side = [&a, &b](const vector2D& p)
        {
            return (b.x() - a.x())*(p.y() - a.y())
                 - (b.y() - a.y())*(p.x() - a.x());
        };
        next.clear();
        const label n = cur.size();
        for (label i = 0; i < n; ++i)
        {
            const vector2D& p = cur[i];
            const vector2D& q = cur[(i + 1) % n];
            const scalar sp = side(p), sq = side(q);
            if (sp >= 0) next.append(p);
            if ((sp >= 0) != (sq >= 0))
            {
                next.append(p + sp/(sp - sq)*(q - p));
            }
        }
        cur.transfer(next);
    }

    scalar a2 = 0;
    const label n = cur.size();
    for (label i = 0; i < n; ++i)
    {
        const vector2D& p = cur[i];
        const vector2D& q = cur[(i + 1) % n];
        a2 += p.x()*q.y() - q.x()*p.y();
    }
    return 0.5*mag(a2);
}


void Foam::fv::rigidPolygon::update()
{
    const Time& time = mesh_.time();
    const scalar t = time.value();
    if (t == updatedTime_ || (times_.size() == 1 && updatedTime_ > -GREAT))
    {
        return;     // this time's, or a fixed solid's
    }
    updatedTime_ = t;

    const scalar dt = time.deltaTValue();
    const vector d = displacement(t);
    Us_ = (dt > 0) ? (d - displacement(t - dt))/dt : Zero;

    // The polygon now, counter-clockwise in (x, z)
    List<vector2D> clip(points0_.size());
    forAll(points0_, i)
    {
        clip[i] = vector2D(points0_[i].x() + d.x(), points0_[i].z() + d.z());
    }
    scalar xLo = GREAT, xHi = -GREAT, zLo = GREAT, zHi = -GREAT;
    for (const vector2D& p : clip)
    {
        xLo = min(xLo, p.x()); xHi = max(xHi, p.x());
        zLo = min(zLo, p.y()); zHi = max(zHi, p.y());
    }

    DynamicList<label> cells;
    DynamicList<scalar> chi;
    forAll(cellFace_, celli)
    {
        const List<vector2D>& f = cellFace_[celli];
        scalar fxLo = GREAT, fxHi = -GREAT, fzLo = GREAT, fzHi = -GREAT;
        for (const vector2D& p : f)
        {
            fxLo = min(fxLo, p.x()); fxHi = max(fxHi, p.x());
            fzLo = min(fzLo, p.y()); fzHi = max(fzHi, p.y());
        }
        if (fxHi < xLo || fxLo > xHi || fzHi < zLo || fzLo > zHi)
        {
            continue;   // the boxes do not overlap
        }
        const scalar a = clippedArea(f, clip);
        if (a > 1e-9*cellArea_[celli])
        {
            cells.append(celli);
            chi.append(min(a/cellArea_[celli], scalar(1)));
        }
    }
    cells_.transfer(cells);
    chi_.transfer(chi);

    if (times_.size() > 1)
    {
        // The volume covered, and the water the solid holds: the solid
        // moves its content with it, so water inside it is water it does
        // not displace
        const volScalarField* alpha =
            mesh_.findObject<volScalarField>("alpha.water");
        scalar covered = 0, water = 0;
        forAll(cells_, i)
        {
            const scalar v = chi_[i]*mesh_.V()[cells_[i]];
            covered += v;
            water += alpha ? v*(*alpha)[cells_[i]] : 0;
        }
        reduce(covered, sumOp<scalar>());
        reduce(water, sumOp<scalar>());

        Info<< type() << " " << name_ << ": displacement " << d
            << ", velocity " << Us_ << ", covers " << covered << " m3";
        if (alpha)
        {
            Info<< ", water inside " << water << " m3";
        }
        Info<< endl;
    }
}


void Foam::fv::rigidPolygon::addPenalty
(
    const volScalarField* rho,
    fvMatrix<vector>& eqn
)
{
    update();

    scalarField& diag = eqn.diag();
    vectorField& source = eqn.source();
    const scalarField& V = mesh_.V();

    // The heaviest fluid's density: a solid full of air is held as firmly
    // as one full of water (1/A there is tau/rhoMax, so the pressure
    // gradient barely moves it)
    const scalar rhoMax = rho ? gMax(rho->primitiveField()) : scalar(1);

    forAll(cells_, i)
    {
        const label celli = cells_[i];
        const scalar k = chi_[i]*rhoMax/tau_;
        // The term -k (U - U_s) of the right side: a matrix holds
        // diag U - source, so the diagonal loses k V and the source k V U_s
        diag[celli] -= k*V[celli];
        source[celli] -= k*V[celli]*Us_;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::rigidPolygon::rigidPolygon
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    points0_(),
    times_(),
    displacements_(),
    tau_(1e-5),
    cellFace_(mesh.nCells()),
    cellArea_(mesh.nCells(), Zero),
    cells_(),
    chi_(),
    Us_(Zero),
    updatedTime_(-GREAT)
{
    read(dict);

    // Each cell's face normal to y (2D: the faces on the empty sides)
    const pointField& pts = mesh.points();
    const vectorField& Sf = mesh.faceAreas();
    forAll(cellFace_, celli)
    {
        for (const label facei : mesh.cells()[celli])
        {
            if (mag(Sf[facei].y()) > 0.99*mag(Sf[facei]))
            {
                const face& f = mesh.faces()[facei];
                List<vector2D>& poly = cellFace_[celli];
                poly.setSize(f.size());
                forAll(f, i)
                {
                    poly[i] = vector2D(pts[f[i]].x(), pts[f[i]].z());
                }
                cellArea_[celli] = mag(Sf[facei]);
                break;
            }
        }
        if (cellFace_[celli].empty())
        {
            FatalErrorInFunction
                << "Cell " << celli << " has no face normal to y: "
                << type() << " " << name_ << " needs a 2D mesh in x-z"
                << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::rigidPolygon::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addPenalty(nullptr, eqn);
}


void Foam::fv::rigidPolygon::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addPenalty(&rho, eqn);
}


bool Foam::fv::rigidPolygon::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }

    coeffs_.readEntry("fields", fieldNames_);
    applied_.setSize(fieldNames_.size(), false);

    points0_ = coeffs_.get<pointField>("points");
    if (points0_.size() < 3)
    {
        FatalIOErrorInFunction(coeffs_)
            << name_ << " needs a polygon of 3 points or more"
            << " in 'points', not " << points0_.size() << exit(FatalIOError);
    }

    tau_ = coeffs_.getCheckOrDefault<scalar>
    (
        "tau", 1e-5, scalarMinMax(VSMALL, GREAT)
    );

    // Counter-clockwise in (x, z), and convex
    {
        const label n = points0_.size();
        scalar a2 = 0;
        for (label i = 0; i < n; ++i)
        {
            const point& p = points0_[i];
            const point& q = points0_[(i + 1) % n];
            a2 += p.x()*q.z() - q.x()*p.z();
        }
        if (a2 < 0)
        {
            std::reverse(points0_.begin(), points0_.end());
        }
        for (label i = 0; i < n; ++i)
        {
            const point& p = points0_[i];
            const point& q = points0_[(i + 1) % n];
            const point& r = points0_[(i + 2) % n];
            const scalar turn =
                (q.x() - p.x())*(r.z() - q.z()) - (q.z() - p.z())*(r.x() - q.x());
            if (turn < 0 || a2 == 0)
            {
                FatalIOErrorInFunction(coeffs_)
                    << name_ << " is not a convex polygon"
                    << " (at point " << (i + 1) % n << " of 'points')"
                    << exit(FatalIOError);
            }
        }
    }

    fileName motionFile;
    if (!coeffs_.readIfPresent("motion", motionFile))
    {
        // A fixed solid
        times_ = scalarList(1, Zero);
        displacements_ = List<vector>(1, Zero);
        Info<< "    fixed solid of " << points0_.size() << " points, tau "
            << tau_ << nl;
        updatedTime_ = -GREAT;
        return true;
    }
    // $FOAM_CASE, and the dictionary's own variables (${case})
    stringOps::inplaceExpand(motionFile, coeffs_, true, false);
    motionFile.expand();
    IFstream is(motionFile);
    if (!is.good())
    {
        FatalIOErrorInFunction(coeffs_)
            << "Cannot open the motion table " << motionFile << " of "
            << name_ << exit(FatalIOError);
    }
    List<Tuple2<scalar, Vector2D<vector>>> table(is);
    if (table.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << "The motion table " << motionFile << " is empty"
            << exit(FatalIOError);
    }
    times_.setSize(table.size());
    displacements_.setSize(table.size());
    forAll(table, i)
    {
        times_[i] = table[i].first();
        displacements_[i] = table[i].second().x();
        if (mag(table[i].second().y()) > 0)
        {
            FatalIOErrorInFunction(coeffs_)
                << "The motion table " << motionFile << " rotates " << name_
                << " at t = " << times_[i] << ": only translations are"
                << " supported" << exit(FatalIOError);
        }
        if (i > 0 && times_[i] <= times_[i - 1])
        {
            FatalIOErrorInFunction(coeffs_)
                << "The times of the motion table " << motionFile
                << " do not increase at entry " << i << exit(FatalIOError);
        }
    }

    Info<< "    solid of " << points0_.size() << " points, motion from "
        << motionFile << " (" << table.size() << " entries, "
        << times_[0] << " to " << times_.last() << " s), tau " << tau_
        << nl;

    updatedTime_ = -GREAT;
    return true;
}


// ************************************************************************* //
