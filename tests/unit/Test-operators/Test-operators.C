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
    Test-operators

Description
    Unit test of the SPH operators (namespace Foam::isph) on a square lattice
    of spacing d0 (cubicBSpline, h = 1.3 d0; rho = 1, m = d0^2, V = d0^2,
    nu = 1, eta^2 = (0.1 h)^2), checked at the particles at least 3 d0
    inside the patch (full kernel support) unless stated otherwise:
    - divergence of a constant field is 0 (everywhere), of
      u = (a x, 0, b z) is a + b within 2%;
    - addLaplacianU of a linear field is ~0, of u = (x^2, 0, 0) is 2 nu
      within 0.2%, and it adds to its result;
    - pressureGradient (eq. 12) of a linear p is grad p within 3%;
    - pressureGradientCorrected of a linear p is grad p to 1e-10 inside and
      where the support is cut by one edge of the patch (its top rows,
      sides and bottom), and at the 36 patch corner particles (support cut
      by two edges, det B > 0.25 there: no fall-back to B = I);
    - sum_j laplacianCoeff_ij (p_i - p_j) for p = (x^2 + z^2)/2 is 2 within
      0.2% (and 0 for a linear p);
    - velocityGradient of a linear u is grad u within 2%;
    - numberDensity (1 within 5e-4, inside and down to a bed) and
      symmetryVector in the interior.
    A second lattice stands on a free-slip bed (mirror particles): the
    mirrors carry the linear fields exactly, so the same operators are
    checked down to the bottom row, reading the mirror arrays; there
    strainRate (the SPS model's S) equals symm(velocityGradient) bit for
    bit.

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
#include <string>

using namespace Foam;
using namespace Foam::isphTest;

// * * * * * * * * * * * * * * * * * Fields  * * * * * * * * * * * * * * * * //

// Linear velocity u = A.r + u0 (x-z only); grad u = A^T (OpenFOAM)
static const tensor A
(
    1.5, 0, 0.8,
    0,   0, 0,
    -0.6, 0, 0.5
);
static const vector u0(0.3, 0, -0.2);

static vector uLinear(const vector& r)
{
    return (A & r) + u0;
}

// Linear pressure
static const vector G(3.0, 0, -9.81);
static const scalar p0 = 250;

static scalar pLinear(const vector& r)
{
    return p0 + (G & r);
}


// * * * * * * * * * * * * * * * * * Lattice * * * * * * * * * * * * * * * * //

struct lattice
{
    List<vector> r;
    labelList i;        // column
    labelList k;        // row
    label ni;
    label nk;
};


static lattice makeLattice
(
    const vector& origin,
    const scalar d0,
    const label ni,
    const label nk
)
{
    lattice L;
    L.ni = ni;
    L.nk = nk;
    L.r.setSize(ni*nk);
    L.i.setSize(ni*nk);
    L.k.setSize(ni*nk);
    label n = 0;
    for (label k = 0; k < nk; ++k)
    {
        for (label i = 0; i < ni; ++i)
        {
            L.r[n] = origin + vector(i*d0, 0, k*d0);
            L.i[n] = i;
            L.k[n] = k;
            ++n;
        }
    }
    return L;
}


//- Largest relative error |a - b|/|b| of vectors over a selection
struct worst
{
    scalar err = 0;
    label n = 0;

    void add(const scalar e)
    {
        err = max(err, e);
        ++n;
    }
};


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    const scalar d0 = 0.01;
    const scalar rho = 1;
    const scalar nu = 1;
    const scalar m = rho*d0*d0;
    const scalar V = m/rho;

    const dictionary kernelDict(IStringStream("type cubicBSpline; hByD0 1.3;")());
    autoPtr<SPHKernel> kPtr(SPHKernel::New(kernelDict, d0));
    const SPHKernel& kernel = kPtr();
    const scalar eta2 = sqr(0.1*kernel.h());
    const scalar W0 = kernel.W(0);

    // ------------------------------------------------------------------ //
    // Part 1: a free 30 x 30 patch (no walls)
    // ------------------------------------------------------------------ //
    {
        const label ni = 30, nk = 30;
        const lattice L(makeLattice(vector(0.1, 0, 0.2), d0, ni, nk));
        const label n = L.r.size();

        const wallGeometry noWalls;
        const mirrorParticles noMirrors;
        cellList cells;
        cells.build(L.r, kernel.support());
        neighbourList nl;
        nl.build(L.r, noMirrors, noWalls, kernel, cells);

        // Distance (in rows/columns) to the nearest patch edge, per side
        auto inner = [&](const label p)
        {
            return L.i[p] >= 3 && L.i[p] < ni - 3
                && L.k[p] >= 3 && L.k[p] < nk - 3;
        };
        // Cut by exactly one edge: top rows, bottom rows, left, right
        auto cutSides = [&](const label p)
        {
            label c = 0;
            if (L.i[p] < 3) ++c;
            if (L.i[p] >= ni - 3) ++c;
            if (L.k[p] < 3) ++c;
            if (L.k[p] >= nk - 3) ++c;
            return c;
        };
        auto topRow = [&](const label p)
        {
            return L.k[p] >= nk - 3 && L.i[p] >= 3 && L.i[p] < ni - 3;
        };

        label nInner = 0;
        for (label p = 0; p < n; ++p) if (inner(p)) ++nInner;
        Info<< "Patch " << ni << " x " << nk << ": " << n << " particles, "
            << nInner << " with full support, " << nl.nPairs() << " pairs"
            << endl;

        // Fields
        vectorField Uconst(n, vector(1.2, 0, -0.7));
        vectorField Ulin(n), Uaxbz(n), Uquad(n);
        scalarField plin(n), pquad(n);
        const scalar a = 1.5, b = 0.5;
        forAll(L.r, p)
        {
            const vector& r = L.r[p];
            Ulin[p] = uLinear(r);
            Uaxbz[p] = vector(a*r.x(), 0, b*r.z());
            Uquad[p] = vector(sqr(r.x()), 0, 0);
            plin[p] = pLinear(r);
            pquad[p] = 0.5*(sqr(r.x()) + sqr(r.z()));
        }
        const vectorField noU;
        const scalarField noP;

        // Divergence
        {
            scalarField div;
            isph::divergence(nl, V, Uconst, noU, div);
            check
            (
                div.size() == n && max(mag(div)) < 1e-9,
                "divergence of a constant field = 0 at all particles: max |div| "
              + num(max(mag(div)))
            );

            isph::divergence(nl, V, Uaxbz, noU, div);
            worst w;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p)) w.add(std::abs(div[p] - (a + b))/(a + b));
            }
            check
            (
                w.n == nInner && w.err < 0.02,
                "divergence of (1.5 x, 0, 0.5 z) = 2 within 2%: worst "
              + num(100*w.err) + "% over " + std::to_string(w.n)
            );

            isph::divergence(nl, V, Ulin, noU, div);
            worst w2;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p)) w2.add(std::abs(div[p] - tr(A))/tr(A));
            }
            check
            (
                w2.err < 0.02,
                "divergence of a general linear u = tr(A) = 2 within 2%: worst "
              + num(100*w2.err) + "%"
            );
        }

        // Laplacian of velocity
        {
            vectorField lap(n, Zero);
            isph::addLaplacianU(nl, m, rho, nu, eta2, Ulin, noU, lap);
            scalar worstLin = 0;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p)) worstLin = max(worstLin, mag(lap[p]));
            }
            // Scale of one pair term: 2 nu |A| V |dW/dr| / d0 ~ |A|/d0
            const scalar scale = mag(A)/d0;
            check
            (
                worstLin < 1e-9*scale,
                "laplacianU of a linear field = 0: max |lap| "
              + num(worstLin) + " (pair scale " + num(scale) + ")"
            );

            lap = Zero;
            isph::addLaplacianU(nl, m, rho, nu, eta2, Uquad, noU, lap);
            worst w;
            scalar worstOther = 0;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p))
                {
                    w.add(std::abs(lap[p].x() - 2*nu)/(2*nu));
                    worstOther =
                        max(worstOther, max(std::abs(lap[p].y()), std::abs(lap[p].z())));
                }
            }
            check
            (
                w.err < 2e-3 && worstOther < 1e-9,
                "laplacianU of (x^2, 0, 0) = (2 nu, 0, 0) within 0.2%: worst "
              + num(100*w.err) + "%, other components " + num(worstOther)
            );

            // Adds to the result
            vectorField lap2(n, vector(1, 0, 2));
            isph::addLaplacianU(nl, m, rho, nu, eta2, Uquad, noU, lap2);
            scalar dev = 0;
            forAll(lap2, p)
            {
                dev = max(dev, mag(lap2[p] - vector(1, 0, 2) - lap[p]));
            }
            check(dev < 1e-12, "addLaplacianU adds to its result: " + num(dev));

            // Viscosity scaling: nu = 0.5 halves it
            vectorField lapHalf(n, Zero);
            isph::addLaplacianU(nl, m, rho, 0.5, eta2, Uquad, noU, lapHalf);
            scalar devHalf = 0;
            forAll(lapHalf, p)
            {
                devHalf = max(devHalf, mag(2*lapHalf[p] - lap[p]));
            }
            check(devHalf < 1e-10, "laplacianU is proportional to nu: " + num(devHalf));
        }

        // Pressure gradient, symmetric (eq. 12)
        {
            vectorField gp;
            isph::pressureGradient(nl, m, rho, plin, noP, gp);
            worst w;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p)) w.add(mag(gp[p] - G/rho)/mag(G/rho));
            }
            check
            (
                gp.size() == n && w.err < 0.03,
                "pressureGradient (eq. 12) of linear p = grad p within 3% inside:"
                " worst " + num(100*w.err) + "%"
            );

            // Does not depend on the density as 1/rho for m = rho V
            vectorField gp2;
            isph::pressureGradient(nl, 2*m, 2*rho, plin, noP, gp2);
            scalar dev = 0;
            forAll(gp, p) dev = max(dev, mag(2*gp2[p] - gp[p])/mag(G));
            check(dev < 1e-12, "pressureGradient scales as 1/rho: " + num(dev));
        }

        // Pressure gradient, corrected
        {
            vectorField gp;
            isph::pressureGradientCorrected(nl, V, rho, plin, noP, gp);
            worst wIn, wTop, wEdge;
            label nCorner = 0, nCornerExact = 0;
            scalar worstCorner = 0;
            for (label p = 0; p < n; ++p)
            {
                const scalar e = mag(gp[p] - G/rho)/mag(G/rho);
                const label c = cutSides(p);
                if (c == 0) wIn.add(e);
                else if (c == 1)
                {
                    wEdge.add(e);
                    if (topRow(p)) wTop.add(e);
                }
                else
                {
                    ++nCorner;
                    if (e < 1e-10) ++nCornerExact;
                    worstCorner = max(worstCorner, e);
                }
            }
            check
            (
                wIn.n == nInner && wIn.err < 1e-10,
                "pressureGradientCorrected of linear p exact inside (1e-10): "
              + num(wIn.err)
            );
            check
            (
                wTop.n == 3*(ni - 6) && wTop.err < 1e-10,
                "pressureGradientCorrected exact in the top 3 rows (support cut"
                " by the top edge, " + std::to_string(wTop.n) + " particles): "
              + num(wTop.err)
            );
            check
            (
                wEdge.err < 1e-10,
                "pressureGradientCorrected exact where one edge cuts the support"
                " (" + std::to_string(wEdge.n) + " particles): " + num(wEdge.err)
            );
            // det B > 0.25 at these corners: B is inverted, no fall-back
            // to B = I, and the gradient is exact there as well
            check
            (
                nCorner == 36 && nCornerExact == nCorner
             && worstCorner < 1e-10,
                "pressureGradientCorrected exact at the " + std::to_string(nCorner)
              + " corner particles (support cut by two edges; 36 expected): "
              + std::to_string(nCornerExact) + " within 1e-10, worst "
              + num(worstCorner)
            );

            // y component 0
            scalar yMax = 0;
            forAll(gp, p) yMax = max(yMax, std::abs(gp[p].y()));
            check(yMax == 0, "pressureGradientCorrected y component = 0");
        }

        // PPE Laplacian coefficient
        {
            worst w;
            scalar worstLin = 0;
            label nNeg = 0, nPos = 0;
            for (label p = 0; p < n; ++p)
            {
                scalar sumQ = 0, sumL = 0;
                for (label pairI = nl.begin(p); pairI < nl.end(p); ++pairI)
                {
                    const label j = nl.j(pairI);
                    const scalar aij = isph::laplacianCoeff
                    (
                        m, rho, rho,
                        nl.rij(p, pairI), nl.gradW(p, pairI), eta2
                    );
                    (aij < 0) ? ++nNeg : ++nPos;
                    sumQ += aij*(pquad[p] - pquad[j]);
                    sumL += aij*(plin[p] - plin[j]);
                }
                if (inner(p))
                {
                    w.add(std::abs(sumQ - 2/rho)/(2/rho));
                    worstLin = max(worstLin, std::abs(sumL));
                }
            }
            check
            (
                w.err < 2e-3,
                "sum_j a_ij (p_i - p_j) for p = (x^2 + z^2)/2 = 2/rho within 0.2%:"
                " worst " + num(100*w.err) + "%"
            );
            check
            (
                worstLin < 1e-9*mag(G)/d0,
                "sum_j a_ij (p_i - p_j) for linear p = 0: max " + num(worstLin)
            );
            check
            (
                nPos == 0 && nNeg == nl.nPairs(),
                "laplacianCoeff a_ij < 0 for every pair (" + std::to_string(nPos)
              + " not)"
            );

            // rho dependence: 8 m/(rho_i + rho_j)^2
            const vector rij(d0, 0, 0.5*d0);
            const vector gW(kernel.gradW(rij, mag(rij)));
            const scalar a1 = isph::laplacianCoeff(m, 1, 1, rij, gW, eta2);
            const scalar a2 = isph::laplacianCoeff(m, 1, 3, rij, gW, eta2);
            check
            (
                std::abs(a2/a1 - 0.25) < 1e-14
             && std::abs(a1 - 2*m*(rij & gW)/(magSqr(rij) + eta2)) < 1e-12*std::abs(a1),
                "laplacianCoeff = 8 m/(rho_i + rho_j)^2 r.gradW/(r^2 + eta^2)"
            );
        }

        // Velocity gradient
        {
            tensorField gu;
            isph::velocityGradient(nl, V, Ulin, noU, gu);
            worst w;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p)) w.add(mag(gu[p] - A.T())/mag(A));
            }
            check
            (
                gu.size() == n && w.err < 0.02,
                "velocityGradient of linear u = A^T (d u_b/d x_a) within 2%: "
                "worst " + num(100*w.err) + "%"
            );

            isph::velocityGradient(nl, V, Uconst, noU, gu);
            check
            (
                max(mag(gu)) < 1e-9,
                "velocityGradient of a constant field = 0: " + num(max(mag(gu)))
            );
        }

        // Number density and symmetry vector
        {
            scalarField ndF, ndA;
            isph::numberDensity(nl, V, W0, ndF, ndA);
            vectorField sv;
            isph::symmetryVector(nl, V, d0, sv);
            worst w;
            scalar svMax = 0;
            scalar topMin = GREAT;
            for (label p = 0; p < n; ++p)
            {
                if (inner(p))
                {
                    w.add(std::abs(ndF[p] - 1));
                    svMax = max(svMax, mag(sv[p]));
                }
                if (topRow(p) && L.k[p] == nk - 1)
                {
                    topMin = min(topMin, sv[p].z());
                }
            }
            check
            (
                w.err < 5e-4 && svMax < 1e-12 && ndF == ndA,
                "numberDensity = 1 within 5e-4 inside (worst " + num(w.err)
              + "), symmetryVector = 0 (" + num(svMax) + "), ndAll = ndFluid"
              " without mirrors"
            );
            check
            (
                topMin > 0.1,
                "symmetryVector at the top row points up: min z "
              + num(topMin)
            );
        }
    }


    // ------------------------------------------------------------------ //
    // Part 2: a patch on a free-slip bed z = 0 (mirrors)
    // ------------------------------------------------------------------ //
    {
        const label ni = 30, nk = 20;
        const lattice L(makeLattice(vector(0.5*d0, 0, 0.5*d0), d0, ni, nk));
        const label n = L.r.size();

        const dictionary wallsDict
        (
            IStringStream
            (
                "bed { points ((-1 0 0) (2 0 0)); condition freeSlip; }"
            )()
        );
        const wallGeometry walls(wallsDict);

        // Fields whose mirror images are the same fields at the mirror
        // points: u = (a x, 0, b z) under free slip, and the hydrostatic
        // p = p0 + rho g (H - z) + c x... (only its z part is mirrored
        // exactly, so c = 0)
        const scalar a = 1.5, b = 0.5;
        const vector g(0, 0, -9.81);
        vectorField U(n);
        scalarField p(n);
        forAll(L.r, q)
        {
            U[q] = vector(a*L.r[q].x(), 0, b*L.r[q].z());
            p[q] = p0 + rho*(g & L.r[q]);
        }
        const vector Gp(rho*g);

        mirrorParticles mirrors;
        mirrors.generate(walls, L.r, U, g, rho, kernel.support());

        cellList cells;
        cells.build(L.r, mirrors.position(), kernel.support());
        neighbourList nl;
        nl.build(L.r, mirrors, walls, kernel, cells);

        scalarField pM(mirrors.size());
        forAll(pM, mi)
        {
            pM[mi] = mirrors.p(mi, p);
        }

        // Mirror fields equal the analytic fields at the mirror points
        scalar devU = 0, devP = 0;
        forAll(pM, mi)
        {
            const vector& rm = mirrors.position()[mi];
            devU = max(devU, mag(mirrors.U()[mi] - vector(a*rm.x(), 0, b*rm.z())));
            devP = max(devP, std::abs(pM[mi] - (p0 + rho*(g & rm))));
        }
        check
        (
            mirrors.size() == 3*ni && devU < 1e-12 && devP < 1e-9,
            "free-slip bed: " + std::to_string(mirrors.size())
          + " mirrors (3 rows) carry u and p exactly: " + num(devU) + ", "
          + num(devP)
        );

        // Particles with a full support in x and below the top truncation
        auto bottom = [&](const label q)
        {
            return L.i[q] >= 3 && L.i[q] < ni - 3 && L.k[q] < nk - 3;
        };

        label nMirrorPairs = 0;
        for (label pairI = 0; pairI < nl.nPairs(); ++pairI)
        {
            if (nl.isMirror(nl.j(pairI))) ++nMirrorPairs;
        }

        scalarField div;
        isph::divergence(nl, V, U, mirrors.U(), div);
        vectorField gp, gpc;
        isph::pressureGradient(nl, m, rho, p, pM, gp);
        isph::pressureGradientCorrected(nl, V, rho, p, pM, gpc);
        tensorField gu;
        isph::velocityGradient(nl, V, U, mirrors.U(), gu);
        const tensor gradU(a, 0, 0, 0, 0, 0, 0, 0, b);
        symmTensorField S;
        isph::strainRate(nl, V, U, mirrors.U(), S);
        label nSymmDiffer = 0;
        for (label q = 0; q < n; ++q)
        {
            nSymmDiffer += (S[q] != symm(gu[q]));
        }

        worst wDiv, wGp, wGpc, wGu, wND;
        scalarField ndF, ndA;
        isph::numberDensity(nl, V, W0, ndF, ndA);
        for (label q = 0; q < n; ++q)
        {
            if (!bottom(q)) continue;
            wDiv.add(std::abs(div[q] - (a + b))/(a + b));
            wGp.add(mag(gp[q] - Gp/rho)/mag(Gp/rho));
            wGpc.add(mag(gpc[q] - Gp/rho)/mag(Gp/rho));
            wGu.add(mag(gu[q] - gradU)/mag(gradU));
            wND.add(std::abs(ndA[q] - 1));
        }

        check
        (
            nMirrorPairs > 0,
            "mirror pairs in the neighbour list: " + std::to_string(nMirrorPairs)
        );
        check
        (
            wDiv.err < 0.02,
            "bed: divergence = a + b within 2% down to the bottom row: worst "
          + num(100*wDiv.err) + "% over " + std::to_string(wDiv.n)
        );
        check
        (
            wGp.err < 0.03,
            "bed: pressureGradient (eq. 12) = rho g / rho within 3%: worst "
          + num(100*wGp.err) + "%"
        );
        check
        (
            wGpc.err < 1e-10,
            "bed: pressureGradientCorrected exact (1e-10): " + num(wGpc.err)
        );
        check
        (
            wGu.err < 0.02,
            "bed: velocityGradient = diag(a, 0, b) within 2%: worst "
          + num(100*wGu.err) + "%"
        );
        check
        (
            S.size() == n && nSymmDiffer == 0,
            "bed: strainRate = symm(velocityGradient), the same bits: "
          + std::to_string(nSymmDiffer) + " of " + std::to_string(n)
          + " differ"
        );
        check
        (
            wND.err < 5e-4,
            "bed: numberDensity (fluid + mirrors) = 1 within 5e-4: worst "
          + num(wND.err)
        );
    }

    return summary();
}


// ************************************************************************* //
