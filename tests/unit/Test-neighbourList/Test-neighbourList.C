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
    Test-neighbourList

Description
    Unit test of cellList and neighbourList.  About 2000 random points
    (fixed seed) in a tank (0,1)x(0,1), some of them clustered (a dense
    blob, points packed into a corner, points within 1e-3 of a wall, an
    exact duplicate), plus the mirror particles of the tank walls
    (mirrorParticles::generate):
    - cellList: sorted() is a permutation, cellStart is monotone, each
      point lies in the cell cellOf() says and in the range of its cell,
      order() lists the fluid points in cell order;
    - neighbourList: for every fluid particle the set of neighbours equals
      the brute-force set {fluid j != i : |r_ij| < support} plus
      {mirror m : |r_i - r_m| < support, mirrorParticles::visible};
      rij = r_i - r_j, W and gradW equal the kernel's; pairs are ordered
      by cell then index; the build is repeatable;
    - the same with a cell size larger than the support and with no
      mirrors at all.

    Prints one line "PASS: ..." or "FAIL: ..." per check; exit status 0 when
    all pass, 1 otherwise.

\*---------------------------------------------------------------------------*/

#include "SPHKernel.H"
#include "cellList.H"
#include "neighbourList.H"
#include "mirrorParticles.H"
#include "wallGeometry.H"
#include "IStringStream.H"
#include "isphTestTools.H"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace Foam;
using namespace Foam::isphTest;

// * * * * * * * * * * * * * * * * * Points  * * * * * * * * * * * * * * * * //

static List<vector> makePoints()
{
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u01(0, 1);
    std::normal_distribution<double> nrm(0, 1);

    DynamicList<vector> pts;

    // Uniform in the tank, away from the walls by 1e-6
    for (label k = 0; k < 1500; ++k)
    {
        pts.append
        (
            vector(1e-6 + (1 - 2e-6)*u01(gen), 0, 1e-6 + (1 - 2e-6)*u01(gen))
        );
    }

    // A dense blob around (0.4, 0.6)
    for (label k = 0; k < 300; ++k)
    {
        pts.append(vector(0.4 + 0.01*nrm(gen), 0, 0.6 + 0.01*nrm(gen)));
    }

    // Packed into the corner (0, 0) and along the wall x = 1
    for (label k = 0; k < 150; ++k)
    {
        pts.append(vector(0.03*u01(gen) + 1e-6, 0, 0.03*u01(gen) + 1e-6));
    }
    for (label k = 0; k < 50; ++k)
    {
        pts.append(vector(1 - 1e-3*u01(gen) - 1e-6, 0, u01(gen)));
    }

    // An exact duplicate and a near duplicate
    pts.append(vector(0.5, 0, 0.5));
    pts.append(vector(0.5, 0, 0.5));
    pts.append(vector(0.5 + 1e-12, 0, 0.5));

    return List<vector>(pts);
}


// * * * * * * * * * * * * * * * * Brute force * * * * * * * * * * * * * * * //

//- Brute-force neighbours of every fluid particle, as sorted index lists
static List<List<label>> bruteForce
(
    const UList<vector>& r,
    const mirrorParticles& mirrors,
    const wallGeometry& walls,
    const scalar support
)
{
    const label n = r.size();
    const UList<vector>& rm = mirrors.position();
    const scalar s2 = support*support;

    List<List<label>> nbrs(n);
    for (label i = 0; i < n; ++i)
    {
        DynamicList<label> list;
        for (label j = 0; j < n; ++j)
        {
            if (j != i && magSqr(r[i] - r[j]) < s2)
            {
                list.append(j);
            }
        }
        forAll(rm, m)
        {
            if
            (
                magSqr(r[i] - rm[m]) < s2
             && mirrorParticles::visible(walls, mirrors.element()[m], r[i])
            )
            {
                list.append(n + m);
            }
        }
        nbrs[i].transfer(list);
    }
    return nbrs;
}


// * * * * * * * * * * * * * * * * Cell list * * * * * * * * * * * * * * * * //

static void checkCellList
(
    const cellList& cells,
    const UList<vector>& a,
    const UList<vector>& b,
    const scalar cellSize,
    const std::string& tag
)
{
    const label na = a.size();
    const label n = na + b.size();
    const labelUList& sorted = cells.sorted();
    const labelUList& cellOf = cells.cellOf();

    // Permutation
    {
        std::vector<label> s(sorted.begin(), sorted.end());
        std::sort(s.begin(), s.end());
        bool ok = (label(s.size()) == n);
        for (label i = 0; ok && i < n; ++i)
        {
            ok = (s[i] == i);
        }
        check(ok, tag + "sorted() is a permutation of 0.." + std::to_string(n - 1));
    }

    // cellStart monotone, range of each cell holds the points of that cell
    {
        bool ok = (cells.cellStart(0) == 0)
            && (cells.cellStart(cells.nCells()) == n);
        for (label c = 0; ok && c < cells.nCells(); ++c)
        {
            ok = cells.cellStart(c) <= cells.cellStart(c + 1);
            for (label s = cells.cellStart(c); ok && s < cells.cellStart(c+1); ++s)
            {
                ok = (cellOf[sorted[s]] == c);
                // stable: increasing index inside a cell
                if (ok && s > cells.cellStart(c))
                {
                    ok = sorted[s - 1] < sorted[s];
                }
            }
        }
        check
        (
            ok,
            tag + "cellStart monotone, cell ranges hold their points in index"
            " order (" + std::to_string(cells.nx()) + " x "
          + std::to_string(cells.nz()) + " cells)"
        );
    }

    // Geometry of the cells: consistent with cellIJ, and the cell size
    // used is the requested one (points of neighbouring cells within
    // one cell of each other)
    {
        bool ok = true;
        scalar xMin = GREAT, zMin = GREAT;
        for (label i = 0; i < n; ++i)
        {
            const vector& r = (i < na) ? a[i] : b[i - na];
            xMin = min(xMin, r.x());
            zMin = min(zMin, r.z());
        }
        for (label i = 0; ok && i < n; ++i)
        {
            const vector& r = (i < na) ? a[i] : b[i - na];
            label ci, ck;
            cells.cellIJ(r, ci, ck);
            ok = (cellOf[i] == ci + cells.nx()*ck)
                && ci >= 0 && ci < cells.nx() && ck >= 0 && ck < cells.nz();
            // Cell i spans [x0 + ci s, x0 + (ci+1) s) with x0 <= xMin
            // (allow rounding at the edges)
            const scalar fx = (r.x() - (xMin - 0.5*cellSize))/cellSize;
            const scalar fz = (r.z() - (zMin - 0.5*cellSize))/cellSize;
            ok = ok
              && fx >= ci - 1e-9 && fx <= ci + 1 + 1e-9
              && fz >= ck - 1e-9 && fz <= ck + 1 + 1e-9;
        }
        check(ok, tag + "cellOf() = cellIJ(), cells of size " + num(cellSize));
    }

    // order(): the fluid points in cell order
    {
        labelList newToOld;
        cells.order(na, newToOld);
        bool ok = (newToOld.size() == na);
        std::vector<bool> seen(na, false);
        for (label k = 0; ok && k < na; ++k)
        {
            ok = newToOld[k] >= 0 && newToOld[k] < na && !seen[newToOld[k]];
            if (ok) seen[newToOld[k]] = true;
            if (ok && k > 0)
            {
                ok = cellOf[newToOld[k - 1]] <= cellOf[newToOld[k]];
            }
        }
        check(ok, tag + "order(nFluid) is a permutation of the fluid in cell order");
    }
}


// * * * * * * * * * * * * * * * Neighbour list  * * * * * * * * * * * * * * //

static void checkNeighbours
(
    const neighbourList& nl,
    const cellList& cells,
    const UList<vector>& r,
    const mirrorParticles& mirrors,
    const wallGeometry& walls,
    const SPHKernel& kernel,
    const std::string& tag
)
{
    const label n = r.size();
    const List<List<label>> brute
    (
        bruteForce(r, mirrors, walls, kernel.support())
    );

    check
    (
        nl.nFluid() == n && nl.offsets().size() == n + 1
     && nl.begin(0) == 0 && nl.end(n - 1) == nl.nPairs(),
        tag + "nFluid = " + std::to_string(n) + ", offsets of size n + 1"
    );

    label nBrute = 0, nBruteMirror = 0, nMirrorPairs = 0;
    label nSetDiff = 0, nDup = 0;
    label nBadRij = 0, nBadW = 0, nBadGradW = 0, nBadOrder = 0;
    scalar maxErrW = 0, maxErrG = 0;
    label firstBad = -1;

    const scalar W0 = kernel.W(0);
    const scalar G0 = mag(kernel.dWdr(kernel.h()));

    for (label i = 0; i < n; ++i)
    {
        nBrute += brute[i].size();
        for (const label j : brute[i])
        {
            if (j >= n) ++nBruteMirror;
        }

        std::vector<label> got;
        for (const label pairI : nl.pairs(i))
        {
            const label j = nl.j(pairI);
            got.push_back(j);
            if (nl.isMirror(j)) ++nMirrorPairs;
            if (j < 0 || j >= n + mirrors.size())
            {
                ++nBadRij;
                continue;
            }
            if (nl.isMirror(j) != (j >= n)) ++nBadRij;

            const vector rj =
                (j < n) ? r[j] : mirrors.position()[j - n];
            const vector rij(r[i] - rj);
            if (mag(nl.rij(i, pairI) - rij) > 1e-15)
            {
                ++nBadRij;
            }

            const scalar rr = mag(rij);
            const scalar eW = std::abs(nl.W(pairI) - kernel.W(rr))/W0;
            const scalar eG =
                mag(nl.gradW(i, pairI) - kernel.gradW(rij, rr))/G0;
            maxErrW = max(maxErrW, eW);
            maxErrG = max(maxErrG, eG);
            if (eW > 1e-12) ++nBadW;
            if (eG > 1e-12) ++nBadGradW;

            // Ordered by cell, then by index
            if (pairI > nl.begin(i))
            {
                const label jPrev = nl.j(pairI - 1);
                const label cPrev = cells.cellOf()[jPrev];
                const label c = cells.cellOf()[j];
                if (cPrev > c || (cPrev == c && jPrev >= j))
                {
                    ++nBadOrder;
                }
            }
        }

        std::vector<label> sortedGot(got);
        std::sort(sortedGot.begin(), sortedGot.end());
        if
        (
            std::adjacent_find(sortedGot.begin(), sortedGot.end())
         != sortedGot.end()
        )
        {
            ++nDup;
        }

        std::vector<label> expected(brute[i].begin(), brute[i].end());
        std::sort(expected.begin(), expected.end());
        if (sortedGot != expected)
        {
            ++nSetDiff;
            if (firstBad < 0) firstBad = i;
        }
    }

    check
    (
        nSetDiff == 0 && nDup == 0,
        tag + "neighbour sets equal the brute force for all "
      + std::to_string(n) + " particles (" + std::to_string(nl.nPairs())
      + " pairs, brute force " + std::to_string(nBrute) + "; "
      + std::to_string(nSetDiff) + " differ"
      + (firstBad >= 0 ? ", first at particle " + std::to_string(firstBad) : "")
      + ", " + std::to_string(nDup) + " with repeats)"
    );
    check
    (
        nMirrorPairs == nBruteMirror,
        tag + "visible mirror pairs " + std::to_string(nMirrorPairs)
      + " = brute force " + std::to_string(nBruteMirror)
    );
    check
    (
        nBadRij == 0,
        tag + "rij = r_i - r_j, isMirror(j) = (j >= nFluid): "
      + std::to_string(nBadRij) + " bad"
    );
    check
    (
        nBadW == 0 && nBadGradW == 0,
        tag + "W and gradW equal the kernel's: max error W/W(0) "
      + num(maxErrW) + ", |gradW|/|dWdr(h)| " + num(maxErrG)
    );
    check
    (
        nBadOrder == 0,
        tag + "pairs ordered by cell then index: "
      + std::to_string(nBadOrder) + " out of order"
    );
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    const scalar d0 = 0.02;
    const scalar rho = 1000;
    const vector g(0, 0, -9.81);

    const dictionary kernelDict(IStringStream("type cubicBSpline; hByD0 1.3;")());
    autoPtr<SPHKernel> kPtr(SPHKernel::New(kernelDict, d0));
    const SPHKernel& kernel = kPtr();
    const scalar support = kernel.support();

    const dictionary wallsDict
    (
        IStringStream
        (
            "tank { points ((0 0 1) (0 0 0) (1 0 0) (1 0 1)); "
            "condition noSlip; }"
        )()
    );
    const wallGeometry walls(wallsDict);

    const List<vector> r(makePoints());
    const vectorField U(r.size(), vector(0.1, 0, -0.2));

    mirrorParticles mirrors;
    mirrors.generate(walls, r, U, g, rho, support);

    Info<< r.size() << " fluid points, " << mirrors.size() << " mirrors, "
        << walls.segments().size() << " segments, "
        << walls.corners().size() << " corners" << endl;

    check
    (
        walls.segments().size() == 3 && walls.corners().size() == 2
     && mirrors.size() > 100,
        "tank: 3 segments, 2 corners, " + std::to_string(mirrors.size())
      + " mirrors"
    );

    // Cells of the support size, fluid + mirrors
    {
        cellList cells;
        cells.build(r, mirrors.position(), support);
        checkCellList(cells, r, mirrors.position(), support, "support cells: ");

        neighbourList nl;
        nl.build(r, mirrors, walls, kernel, cells);
        checkNeighbours(nl, cells, r, mirrors, walls, kernel, "support cells: ");

        // Repeatable
        neighbourList nl2;
        nl2.build(r, mirrors, walls, kernel, cells);
        bool same = (nl2.nPairs() == nl.nPairs());
        for (label i = 0; same && i < nl.nFluid(); ++i)
        {
            for (const label p : nl.pairs(i))
            {
                same = same && nl.j(p) == nl2.j(p) && nl.W(p) == nl2.W(p)
                    && nl.gradW(i, p) == nl2.gradW(i, p)
                    && nl.rij(i, p) == nl2.rij(i, p);
            }
        }
        check(same, "second build gives the same list, bitwise");

        // r_ij stays the build's when the particles move after it (the
        // corrector moves them before the shifting uses the list)
        {
            List<vector> rMoved(r);
            neighbourList nl3;
            nl3.build(rMoved, mirrors, walls, kernel, cells);
            for (vector& ri : rMoved)
            {
                ri += vector(0.3*d0, 0, -0.2*d0);
            }
            bool kept = true;
            for (label i = 0; kept && i < nl3.nFluid(); ++i)
            {
                for (const label p : nl3.pairs(i))
                {
                    kept = kept && nl3.rij(i, p) == nl.rij(i, p)
                        && nl3.gradW(i, p) == nl.gradW(i, p);
                }
            }
            check(kept, "r_ij and grad W of the build after the points move");
        }

        // Rebuild of the same objects with fewer points (storage reuse)
        const List<vector> rHalf(SubList<vector>(r, r.size()/2));
        mirrorParticles mHalf;
        mHalf.generate(walls, rHalf, SubList<vector>(U, rHalf.size()), g, rho, support);
        cells.build(rHalf, mHalf.position(), support);
        nl.build(rHalf, mHalf, walls, kernel, cells);
        checkNeighbours(nl, cells, rHalf, mHalf, walls, kernel, "rebuilt, half the points: ");
    }

    // Larger cells (1.7 support)
    {
        cellList cells;
        cells.build(r, mirrors.position(), 1.7*support);
        checkCellList(cells, r, mirrors.position(), 1.7*support, "1.7 support cells: ");
        neighbourList nl;
        nl.build(r, mirrors, walls, kernel, cells);
        checkNeighbours(nl, cells, r, mirrors, walls, kernel, "1.7 support cells: ");
    }

    // No walls, no mirrors, WendlandC2
    {
        const dictionary wd(IStringStream("type WendlandC2; hByD0 1.5;")());
        autoPtr<SPHKernel> k2(SPHKernel::New(wd, d0));
        const wallGeometry noWalls;
        const mirrorParticles noMirrors;
        cellList cells;
        cells.build(r, k2->support());
        checkCellList(cells, r, UList<vector>(), k2->support(), "no mirrors, WendlandC2: ");
        neighbourList nl;
        nl.build(r, noMirrors, noWalls, k2(), cells);
        checkNeighbours(nl, cells, r, noMirrors, noWalls, k2(), "no mirrors, WendlandC2: ");
    }

    return summary();
}


// ************************************************************************* //
