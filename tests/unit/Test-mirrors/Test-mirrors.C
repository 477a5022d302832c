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
Application
    Test-mirrors

Description
    Unit test of mirrorParticles and of the wall elements of wallGeometry
    (cubicBSpline, h = 1.3 d0, d0 = 0.02), on square lattices at
    (i + 1/2) d0:
    - tank (0,1)x(0,1) listed counter-clockwise, filled to z = 0.6: the
      number density (isph::numberDensity, fluid + visible mirrors, W(0)
      V self term) of every particle whose support is not cut by the free
      surface, the two 90 degree concave corner particles included,
      equals the interior (full lattice) value within 1e-12 relative
      (2.4e-15 reached: the reflections complete the lattice);
      every mirror lies outside the fluid; segment mirrors are the
      reflections of their sources, corner mirrors the point reflections;
    - velocity rules: no-slip u_m = 2 U_w - u_k; free-slip: the tangential
      part (relative to U_w) kept and the normal part reversed at a
      segment, both reversed at a concave corner; Uslip() follows the
      free-slip rule whatever the condition; updateVelocity() recomputes
      them from new source velocities;
    - pressure offset p_m - p_k = rho (g - a_w).(r_m - r_k), also for an
      accelerating wall (setMotion);
    - a convex 90 degree corner (an L-shaped step, fluid above:
      ((0 0 0.5) (0.5 0 0.5) (0.5 0 0) (1 0 0))): every fluid particle near
      the step (support not cut by the ends of the patch) has the interior
      number density within 1e-12 and no visible mirror lies in the fluid;
    - a 135 degree concave corner (a bed meeting a 45 degree slope, both
      halfway between lattice rows): the number density away from the slope
      equals the interior value within 1e-12, near the slope within 1%,
      near the corner within 10% (the particles off by more than 1e-3
      reported), and it jumps by at most 0.002% across the walls' normals
      through the corner;
    - at flat walls, 90 degree corners and the 135 degree corner no two
      visible mirrors of a particle coincide and none coincides with a
      fluid particle;
    - the interior number density of the lattice is 1 within 5e-4.

    Prints one line "PASS: ..." or "FAIL: ..." per check; exit status 0 when
    all pass, 1 otherwise.

\*---------------------------------------------------------------------------*/

#include "SPHKernel.H"
#include "cellList.H"
#include "neighbourList.H"
#include "mirrorParticles.H"
#include "wallGeometry.H"
#include "sphOperators.H"
#include "IStringStream.H"
#include "isphTestTools.H"

#include <cmath>
#include <functional>
#include <string>

using namespace Foam;
using namespace Foam::isphTest;

static std::string str(const vector& v)
{
    return "(" + num(v.x()) + " " + num(v.z()) + ")";
}


// * * * * * * * * * * * * * * * * * * Setup * * * * * * * * * * * * * * * * //

static const scalar d0 = 0.02;
static const scalar rho = 1000;
static const vector g(0, 0, -9.81);


static wallGeometry makeWalls(const std::string& s)
{
    return wallGeometry(dictionary(IStringStream(s)()));
}


//- Lattice points (i + 1/2) d0, (k + 1/2) d0 for i < ni, k < nk where
//  keep(i, k)
static List<vector> lattice
(
    const label ni,
    const label nk,
    const std::function<bool(label, label)>& keep
)
{
    DynamicList<vector> pts;
    for (label k = 0; k < nk; ++k)
    {
        for (label i = 0; i < ni; ++i)
        {
            if (keep(i, k))
            {
                pts.append(vector((i + 0.5)*d0, 0, (k + 0.5)*d0));
            }
        }
    }
    return List<vector>(pts);
}


//- Number density of a particle with a full lattice support
static scalar interiorDensity(const SPHKernel& kernel)
{
    scalar sum = 0;
    for (label a = -5; a <= 5; ++a)
    {
        for (label b = -5; b <= 5; ++b)
        {
            sum += kernel.W(d0*std::sqrt(scalar(a*a + b*b)));
        }
    }
    return sum*d0*d0;
}


//- Mirrors, cells and neighbours of a set of particles
struct mirrorSetup
{
    mirrorParticles mirrors;
    cellList cells;
    neighbourList nl;
    scalarField nd;         // fluid + visible mirrors
    scalarField ndFluid;
    scalarField ndOwn;      // summed here from the neighbour list

    mirrorSetup
    (
        const wallGeometry& walls,
        const UList<vector>& r,
        const UList<vector>& U,
        const SPHKernel& kernel
    )
    {
        mirrors.generate(walls, r, U, g, rho, kernel.support());
        cells.build(r, mirrors.position(), kernel.support());
        nl.build(r, mirrors, walls, kernel, cells);
        isph::numberDensity(nl, d0*d0, kernel.W(0), ndFluid, nd);

        ndOwn.setSize(r.size());
        forAll(r, i)
        {
            scalar s = kernel.W(0);
            for (const label p : nl.pairs(i))
            {
                s += nl.W(p);
            }
            ndOwn[i] = s*d0*d0;
        }
    }
};


//- No two mirrors visible from a particle at the same place, and no
//  visible mirror on a fluid particle (images counted twice)
static void checkDistinct
(
    const mirrorSetup& s,
    const UList<vector>& r,
    const std::string& tag
)
{
    const label n = r.size();
    label nDup = 0, nOnFluid = 0, firstDup = -1;
    const scalar tol2 = sqr(1e-9);
    for (label i = 0; i < n; ++i)
    {
        for (const label p : s.nl.pairs(i))
        {
            const label j = s.nl.j(p);
            if (!s.nl.isMirror(j)) continue;
            const vector& rm = s.mirrors.position()[j - n];
            for (label q = p + 1; q < s.nl.end(i); ++q)
            {
                const label k = s.nl.j(q);
                if
                (
                    s.nl.isMirror(k)
                 && magSqr(s.mirrors.position()[k - n] - rm) < tol2
                )
                {
                    ++nDup;
                    if (firstDup < 0) firstDup = i;
                }
            }
            for (const label q : s.nl.pairs(i))
            {
                const label k = s.nl.j(q);
                if (!s.nl.isMirror(k) && magSqr(r[k] - rm) < tol2)
                {
                    ++nOnFluid;
                }
            }
        }
    }
    std::string where;
    if (firstDup >= 0)
    {
        const label i = firstDup;
        where = ", first seen from particle " + str(r[i]) + ":";
        for (const label p : s.nl.pairs(i))
        {
            const label j = s.nl.j(p);
            if (!s.nl.isMirror(j)) continue;
            for (label q = p + 1; q < s.nl.end(i); ++q)
            {
                const label k = s.nl.j(q);
                if
                (
                    s.nl.isMirror(k)
                 && magSqr
                    (
                        s.mirrors.position()[k - n]
                      - s.mirrors.position()[j - n]
                    ) < tol2
                )
                {
                    where +=
                        " " + str(s.mirrors.position()[j - n])
                      + " (source " + str(r[s.mirrors.source()[j - n]])
                      + ", elements " + std::to_string(s.mirrors.element()[j - n])
                      + " and " + std::to_string(s.mirrors.element()[k - n])
                      + ")";
                }
            }
        }
    }
    const std::string what
    (
        tag + "no visible mirror counted twice (" + std::to_string(nDup)
      + " coincident visible pairs" + where + "), none on a fluid particle ("
      + std::to_string(nOnFluid) + ")"
    );
    check(nDup == 0 && nOnFluid == 0, what);
}


// * * * * * * * * * * * * * * * * * * Tank  * * * * * * * * * * * * * * * * //

static void testTank(const SPHKernel& kernel, const scalar nd0)
{
    const std::string tag("tank: ");
    wallGeometry walls
    (
        makeWalls
        (
            "tank { points ((0 0 1) (0 0 0) (1 0 0) (1 0 1));"
            " condition noSlip; }"
        )
    );

    check
    (
        walls.segments().size() == 3 && walls.corners().size() == 2
     && !walls.corners()[0].convex && !walls.corners()[1].convex,
        tag + "3 segments, 2 concave corners"
    );

    // 50 x 30 particles: water depth 0.6
    const label ni = 50, nk = 30;
    const List<vector> r(lattice(ni, nk, [](label, label){ return true; }));
    vectorField U(r.size());
    forAll(r, i)
    {
        U[i] = vector(std::sin(7*r[i].x() + 3*r[i].z()), 0, std::cos(5*r[i].x() - 2*r[i].z()));
    }

    const mirrorSetup s(walls, r, U, kernel);
    const mirrorParticles& M = s.mirrors;

    checkDistinct(s, r, tag);

    // Number density below the free-surface band (3 d0 from the top)
    scalar worst = 0, worstCorner = 0;
    label nChecked = 0, nCorner = 0;
    vector worstAt(Zero);
    forAll(r, i)
    {
        if (r[i].z() > nk*d0 - 3*d0) continue;
        const scalar e = std::abs(s.nd[i] - nd0)/nd0;
        if (e > worst) { worst = e; worstAt = r[i]; }
        ++nChecked;
        if (min(r[i].x(), 1 - r[i].x()) < 3*d0 && r[i].z() < 3*d0)
        {
            worstCorner = max(worstCorner, e);
            ++nCorner;
        }
    }
    check
    (
        worst < 1e-12 && nChecked == ni*(nk - 3),
        tag + "number density of " + std::to_string(nChecked)
      + " particles = interior " + num(nd0) + " within 1e-12: worst "
      + num(worst) + " at " + str(worstAt)
    );
    check
    (
        worstCorner < 1e-3 && nCorner == 18,
        tag + "the " + std::to_string(nCorner) + " particles within 3 d0 of"
        " the 90 degree corners: worst " + num(worstCorner)
    );
    check
    (
        max(mag(s.nd - s.ndOwn)) < 1e-12,
        tag + "isph::numberDensity = W(0) V + sum_j W_ij V over the list"
    );

    // The fluid-only density is below the interior value at the walls
    {
        label i0 = 0;   // particle (0.01, 0.01)
        check
        (
            s.ndFluid[i0] < 0.7*nd0 && s.nd[i0] > s.ndFluid[i0],
            tag + "corner particle: fluid-only density " + num(s.ndFluid[i0])
          + " < all " + num(s.nd[i0])
        );
    }

    // Every mirror outside the fluid region, at the right place
    {
        label nInside = 0, nBadPos = 0;
        label nSeg = 0, nCorn = 0;
        forAll(M.position(), m)
        {
            const vector& rm = M.position()[m];
            if (rm.x() > 0 && rm.x() < 1 && rm.z() > 0) ++nInside;

            const vector& rk = r[M.source()[m]];
            const label e = M.element()[m];
            vector expected;
            if (e < walls.segments().size())
            {
                ++nSeg;
                const wallGeometry::segment& sg = walls.segments()[e];
                expected = rk - 2*((rk - sg.start) & sg.n)*sg.n;
            }
            else
            {
                ++nCorn;
                expected = 2*walls.corners()[e - walls.segments().size()].p - rk;
            }
            if (mag(rm - expected) > 1e-14 || rm.y() != 0) ++nBadPos;
        }
        check
        (
            nInside == 0,
            tag + "all " + std::to_string(M.size()) + " mirrors lie outside"
            " the fluid: " + std::to_string(nInside) + " inside"
        );
        // 3 rows along 2 side walls (30 rows deep) and the bed (50), 2 x 6
        // corner images (the lattice points within the support of a corner)
        check
        (
            nBadPos == 0 && nSeg == 3*(2*nk + ni) && nCorn == 2*6,
            tag + std::to_string(nSeg) + " segment mirrors (reflections) and "
          + std::to_string(nCorn) + " corner mirrors (point reflections): "
          + std::to_string(nBadPos) + " misplaced"
        );
    }

    // Mirror velocity rules: no-slip, at rest
    auto velocityErrors = [&]
    (
        const mirrorParticles& mm,
        const UList<vector>& Uk,
        const vector& Uw,
        const bool freeSlip,
        const bool slipField
    )
    {
        scalar err = 0;
        const UList<vector>& Um = slipField ? mm.Uslip() : mm.U();
        forAll(mm.position(), m)
        {
            const label k = mm.source()[m];
            const label e = mm.element()[m];
            const vector rel(Uk[k] - Uw);
            vector expected;
            if (!freeSlip || e >= walls.segments().size())
            {
                // no-slip, or a concave corner: both parts reversed
                expected = Uw - rel;
            }
            else
            {
                const vector& n = walls.segments()[e].n;
                const vector t(n ^ vector(0, 1, 0));
                expected = Uw + (rel & t)*t - (rel & n)*n;
            }
            err = max(err, mag(Um[m] - expected));
        }
        return err;
    };

    check
    (
        velocityErrors(M, U, Zero, false, false) < 1e-14,
        tag + "no-slip at rest: u_m = -u_k: "
      + num(velocityErrors(M, U, Zero, false, false))
    );
    check
    (
        velocityErrors(M, U, Zero, true, true) < 1e-14,
        tag + "no-slip wall: Uslip() follows the free-slip rule: "
      + num(velocityErrors(M, U, Zero, true, true))
    );

    // Pressure offset, wall at rest
    {
        scalar err = 0;
        scalarField p(r.size());
        forAll(r, i) p[i] = 1234.5 + 0.1*i;
        forAll(M.position(), m)
        {
            const label k = M.source()[m];
            const scalar expected = rho*(g & (M.position()[m] - r[k]));
            err = max(err, std::abs(M.pOffset()[m] - expected));
            err = max(err, std::abs(M.p(m, p) - (p[k] + expected)));
        }
        check
        (
            err < 1e-9,
            tag + "pOffset = rho g.(r_m - r_k), p(m) = p_k + pOffset: "
          + num(err)
        );
    }

    // Moving, accelerating wall; free slip; updateVelocity
    {
        wallGeometry moving
        (
            makeWalls
            (
                "tank { points ((0 0 1) (0 0 0) (1 0 0) (1 0 1));"
                " condition freeSlip; }"
            )
        );
        const vector Uw(0.3, 0, -0.1);
        const vector aw(1.5, 0, 0.5);
        moving.setMotion(0, Uw, aw);

        mirrorParticles mm;
        mm.generate(moving, r, U, g, rho, kernel.support());

        scalar errU = 0, errP = 0, errNoSlip = 0;
        forAll(mm.position(), m)
        {
            const label k = mm.source()[m];
            const label e = mm.element()[m];
            const vector rel(U[k] - Uw);
            vector expected;
            if (e >= moving.segments().size())
            {
                expected = Uw - rel;
            }
            else
            {
                const vector& n = moving.segments()[e].n;
                const vector t(n ^ vector(0, 1, 0));
                expected = Uw + (rel & t)*t - (rel & n)*n;
            }
            errU = max(errU, mag(mm.U()[m] - expected));
            errNoSlip = max(errNoSlip, mag(mm.Uslip()[m] - expected));
            errP = max
            (
                errP,
                std::abs
                (
                    mm.pOffset()[m]
                  - rho*((g - aw) & (mm.position()[m] - r[k]))
                )
            );
        }
        check
        (
            errU < 1e-14 && errNoSlip < 1e-14,
            tag + "free slip, moving wall: tangential part of u_k - U_w kept,"
            " normal reversed (both at corners); U() = Uslip(): "
          + num(errU) + ", " + num(errNoSlip)
        );
        check
        (
            errP < 1e-9,
            tag + "accelerating wall: pOffset = rho (g - a_w).(r_m - r_k): "
          + num(errP)
        );

        // No-slip moving wall
        wallGeometry movingNoSlip
        (
            makeWalls
            (
                "tank { points ((0 0 1) (0 0 0) (1 0 0) (1 0 1));"
                " condition noSlip; }"
            )
        );
        movingNoSlip.setMotion(0, Uw, aw);
        mirrorParticles mn;
        mn.generate(movingNoSlip, r, U, g, rho, kernel.support());
        scalar errN = 0;
        forAll(mn.position(), m)
        {
            errN = max(errN, mag(mn.U()[m] - (2*Uw - U[mn.source()[m]])));
        }
        check
        (
            errN < 1e-14 && mn.size() == mm.size(),
            tag + "no-slip, moving wall: u_m = 2 U_w - u_k: " + num(errN)
        );

        // updateVelocity with new source velocities
        vectorField U2(U.size());
        forAll(U2, i) U2[i] = vector(0.5 - r[i].z(), 0, 0.25*r[i].x());
        mn.updateVelocity(movingNoSlip, r, U2);
        scalar errUpd = 0;
        forAll(mn.position(), m)
        {
            errUpd = max(errUpd, mag(mn.U()[m] - (2*Uw - U2[mn.source()[m]])));
        }
        check
        (
            errUpd < 1e-14,
            tag + "updateVelocity: u_m = 2 U_w - u_k of the new velocities: "
          + num(errUpd)
        );
    }
}


// * * * * * * * * * * * * * * * Convex corner * * * * * * * * * * * * * * * //

static void testConvex(const SPHKernel& kernel, const scalar nd0)
{
    const std::string tag("L-step: ");
    const wallGeometry walls
    (
        makeWalls
        (
            "step { points ((0 0 0.5) (0.5 0 0.5) (0.5 0 0) (1 0 0));"
            " condition noSlip; }"
        )
    );

    check
    (
        walls.segments().size() == 3 && walls.corners().size() == 2
     && walls.corners()[0].convex && !walls.corners()[1].convex
     && mag(walls.corners()[0].p - point(0.5, 0, 0.5)) < 1e-15,
        tag + "corner (0.5, 0.5) convex, corner (0.5, 0) concave"
    );

    // Fluid: above z = 0.5 for x < 0.5, above z = 0 for x > 0.5, inside
    // the patch 0.1 < x < 0.9, z < 0.9 (lattice columns 5..44, rows < 45)
    auto inFluid = [](const vector& r)
    {
        return (r.x() < 0.5 && r.z() > 0.5) || (r.x() > 0.5 && r.z() > 0);
    };
    const List<vector> r
    (
        lattice
        (
            45, 45,
            [](label i, label k)
            {
                return i >= 5 && (i >= 25 || k >= 25);
            }
        )
    );
    const vectorField U(r.size(), vector(0.2, 0, 0.1));
    const mirrorSetup s(walls, r, U, kernel);

    checkDistinct(s, r, tag);

    // Checked: support not cut by the patch edges x = 0.1, 0.9, z = 0.9
    scalar worst = 0, worstNear = 0;
    label nChecked = 0, nNear = 0;
    vector worstAt(Zero);
    forAll(r, i)
    {
        const vector& ri = r[i];
        if (ri.x() < 0.1 + 3*d0 || ri.x() > 0.9 - 3*d0 || ri.z() > 0.9 - 3*d0)
        {
            continue;
        }
        const scalar e = std::abs(s.nd[i] - nd0)/nd0;
        if (e > worst) { worst = e; worstAt = ri; }
        ++nChecked;
        if (mag(ri - point(0.5, 0, 0.5)) < 3*d0)
        {
            worstNear = max(worstNear, e);
            ++nNear;
        }
    }
    check
    (
        worst < 1e-12 && nChecked > 1000,
        tag + "number density of " + std::to_string(nChecked)
      + " particles = interior within 1e-12: worst " + num(worst) + " at "
      + str(worstAt)
    );
    check
    (
        worstNear < 1e-3 && nNear > 10,
        tag + std::to_string(nNear) + " particles within 3 d0 of the convex"
        " corner: worst " + num(worstNear)
    );

    // No visible mirror inside the fluid; no mirror at all inside it
    {
        label nVisibleInside = 0, nInside = 0, nCornerVisible = 0;
        const label nFluid = r.size();
        for (label p = 0; p < s.nl.nPairs(); ++p)
        {
            const label j = s.nl.j(p);
            if (!s.nl.isMirror(j)) continue;
            const label m = j - nFluid;
            if (inFluid(s.mirrors.position()[m])) ++nVisibleInside;
            if (s.mirrors.element()[m] == walls.segments().size()) ++nCornerVisible;
        }
        forAll(s.mirrors.position(), m)
        {
            if (inFluid(s.mirrors.position()[m])) ++nInside;
        }
        check
        (
            nVisibleInside == 0 && nInside == 0 && nCornerVisible > 0,
            tag + std::to_string(s.mirrors.size()) + " mirrors, "
          + std::to_string(nCornerVisible) + " convex-corner pairs: "
          + std::to_string(nVisibleInside) + " visible mirror pairs and "
          + std::to_string(nInside) + " mirrors inside the fluid"
        );
    }

    // Convex corner: free-slip rule with n from the corner to the source
    {
        const wallGeometry fs
        (
            makeWalls
            (
                "step { points ((0 0 0.5) (0.5 0 0.5) (0.5 0 0) (1 0 0));"
                " condition freeSlip; }"
            )
        );
        vectorField Uk(r.size());
        forAll(Uk, i) Uk[i] = vector(0.3 + r[i].z(), 0, -0.2*r[i].x());
        mirrorParticles mm;
        mm.generate(fs, r, Uk, g, rho, kernel.support());
        const label cornerE = fs.segments().size();
        scalar err = 0;
        label n = 0;
        forAll(mm.position(), m)
        {
            if (mm.element()[m] != cornerE) continue;
            const vector& rk = r[mm.source()[m]];
            const vector nrm((rk - fs.corners()[0].p)/mag(rk - fs.corners()[0].p));
            const vector& uk = Uk[mm.source()[m]];
            const vector expected(uk - 2*(uk & nrm)*nrm);
            err = max(err, mag(mm.U()[m] - expected));
            ++n;
        }
        check
        (
            n > 0 && err < 1e-14,
            tag + "free slip at the convex corner (" + std::to_string(n)
          + " mirrors): normal from the corner to the source reversed: "
          + num(err)
        );
    }
}


// * * * * * * * * * * * * * * * 135 degrees  * * * * * * * * * * * * * * * //

//- Bed z = 0 up to x = 0.49, then a 45 degree slope x - z = 0.49: the
//  slope runs halfway between two diagonals of the lattice, as the bed runs
//  halfway between two rows (the mirror images of the lattice across the
//  slope are the lattice again).  The corner's normal to the bed, x = 0.49,
//  is then a lattice column (for any bed and slope at half spacing).
static void testObtuse(const SPHKernel& kernel, const scalar nd0)
{
    const scalar cx = 0.49;
    const std::string tag("135 degree corner at x = " + num(cx) + ": ");

    const wallGeometry walls
    (
        makeWalls
        (
            "bed { points ((0 0 0) (" + num(cx) + " 0 0) ("
          + num(cx + 0.5) + " 0 0.5)); condition noSlip; }"
        )
    );
    check
    (
        walls.corners().size() == 1 && !walls.corners()[0].convex
     && mag(walls.corners()[0].p - point(cx, 0, 0)) < 1e-15,
        tag + "one concave corner"
    );

    // Lattice in 0.1 < x, z < 0.44, x - z < cx (i - k <= 24)
    const List<vector> r
    (
        lattice
        (
            50, 22,
            [](label i, label k){ return i >= 5 && i - k <= 24; }
        )
    );
    const vectorField U(r.size(), Zero);
    const mirrorSetup s(walls, r, U, kernel);

    // The images of the bed and of the slope are blended behind the
    // corner (wallGeometry): none coincides
    checkDistinct(s, r, tag);

    const point c(cx, 0, 0);
    scalar worstSlope = 0, worstCorner = 0, worstBed = 0;
    vector atCorner(Zero), atSlope(Zero);
    label nSlope = 0, nCorner = 0, nBed = 0;
    forAll(r, i)
    {
        const vector& ri = r[i];
        if (ri.x() < 0.1 + 3*d0 || ri.z() > 22*d0 - 3*d0) continue;
        const scalar e = std::abs(s.nd[i] - nd0)/nd0;
        const scalar dSlope = (cx - (ri.x() - ri.z()))/std::sqrt(2.0);
        if (mag(ri - c) < 4*d0)
        {
            if (e > worstCorner) { worstCorner = e; atCorner = ri; }
            ++nCorner;
            if (e > 1e-3)
            {
                label nSeen[3] = {0, 0, 0};
                for (const label p : s.nl.pairs(i))
                {
                    const label j = s.nl.j(p);
                    if (s.nl.isMirror(j))
                    {
                        ++nSeen[s.mirrors.element()[j - r.size()]];
                    }
                }
                Info<< "INFO: " << tag.c_str() << "particle "
                    << str(ri).c_str() << ": number density / interior "
                    << s.nd[i]/nd0 << ", visible mirrors of bed, slope,"
                    << " corner: " << nSeen[0] << ' ' << nSeen[1] << ' '
                    << nSeen[2] << endl;
            }
        }
        else if (dSlope < 3*d0)
        {
            if (e > worstSlope) { worstSlope = e; atSlope = ri; }
            ++nSlope;
        }
        else
        {
            worstBed = max(worstBed, e);
            ++nBed;
        }
    }
    check
    (
        worstBed < 1e-12,
        tag + std::to_string(nBed) + " particles away from the slope (bed,"
        " interior): worst " + num(worstBed) + " (1e-12)"
    );
    check
    (
        worstSlope < 0.01,
        tag + std::to_string(nSlope) + " particles within 3 d0 of the slope,"
        " away from the corner: worst " + num(100*worstSlope) + "% at "
      + str(atSlope) + " (1%)"
    );
    // Within 4 d0 of a 135 degree corner the images of the bed (on the
    // lattice) and of the slope (off it) meet along a seam behind the
    // corner (wallGeometry: obtuse corners have no corner element, their
    // extended images are blended by weight), so the
    // first-row particle on the bed's normal through the corner sees them
    // crowd: 8.6 % high at t = 0.  Asserted: 10 %.  (The point images this
    // replaced gave 6.8 % here but folded the fluid: a particle crossing
    // that normal lost two images at once.)
    check
    (
        worstCorner < 0.10 && nCorner > 5,
        tag + std::to_string(nCorner) + " particles within 4 d0 of the"
        " corner: worst " + num(100*worstCorner) + "% at " + str(atCorner)
      + " (10%)"
    );

    // A particle stepping across either wall's normal through the corner
    // keeps its number density (the point images of a corner element would
    // fold the fluid there: two images lost at once)
    const vector nBedC(0, 0, 1);
    const vector nSlopeC(-1/std::sqrt(2.0), 0, 1/std::sqrt(2.0));
    scalar jumpMax = 0;
    for (const vector& nDir : {nBedC, nSlopeC})
    {
        const vector tDir(nDir.z(), 0, -nDir.x());
        for (const scalar a : {0.4*d0, 1.1*d0, 1.7*d0})
        {
            scalar ndSide[2];
            for (label side = 0; side < 2; ++side)
            {
                List<vector> rp(r);
                rp.append(c + a*nDir + (side ? 1e-7 : -1e-7)*tDir);
                const vectorField Up(rp.size(), Zero);
                const mirrorSetup sp(walls, rp, Up, kernel);
                ndSide[side] = sp.nd[rp.size() - 1];
            }
            jumpMax = max(jumpMax, std::abs(ndSide[1] - ndSide[0])/nd0);
        }
    }
    check
    (
        jumpMax < 2e-5,
        tag + "number density across the walls' normals through the corner:"
        " largest jump " + num(100*jumpMax) + "% (0.002%)"
    );
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    const dictionary kernelDict(IStringStream("type cubicBSpline; hByD0 1.3;")());
    autoPtr<SPHKernel> kPtr(SPHKernel::New(kernelDict, d0));
    const scalar nd0 = interiorDensity(kPtr());

    check
    (
        std::abs(nd0 - 1) < 5e-4,
        "interior number density of the lattice " + num(nd0)
      + " (1 within 5e-4)"
    );

    testTank(kPtr(), nd0);
    testConvex(kPtr(), nd0);
    testObtuse(kPtr(), nd0);

    return summary();
}


// ************************************************************************* //
