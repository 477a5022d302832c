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
    Test-ppe

Description
    Unit test of ppeAssembler and the PPE solvers (BiCGStabILU, sparseLU)
    with manufactured solutions.  A lattice of water (d0 = 0.01, 40 x 30,
    rho = 1000, g = (0 0 -9.81), cubicBSpline h = 1.3 d0) stands in a box
    with no-slip walls on three sides (mirror particles); its top row is
    the free surface (flag 1, Dirichlet value pSurface), the free surface
    itself at H = 30 d0, half a spacing above the top row.
    - Hydrostatic: divU = 0, pOld = 0, pSurface = rho g (H - z); the
      pressure of both solvers equals rho g (H - z) within 1% (L2
      relative; the support of the second row is cut by the surface, and
      the water below is offset by a constant 0.124 rho g d0, 0.70% here),
      the offset is constant below the third row (grad p exact), the
      largest error of each of the 7 rows below the surface row is at most
      0.14 rho g d0 in the first and in [0.12, 0.125] rho g d0 below, both
      solvers agree to 1e-6, both converge; with the two top rows
      Dirichlet (complete supports for every unknown) p is exact to 1e-8;
    - the matrix: nRows = particles below the surface, written by
      ppeSystemWriter and read back to the bit, rows with sorted
      unique columns in range, positive diagonal, symmetric to 1e-14
      (relative), row sums zero where no
      neighbour is a surface particle, rhs consistent with the mirror
      pressure offsets; scatter writes pSurface at the surface;
    - a warm start of BiCGStabILU from the (sparseLU) answer takes at most
      2 iterations;
    - a droplet lying on a wall is a surface particle (isolatedThreshold);
    - a pair of spray particles almost on top of each other are surface
      particles with sparseNeighbours 6 (inner by default);
    - a clumped pair in the top row, whose number density is that of the
      interior, are surface particles by the scan region;
    - freeSurfaceDetector with its defaults flags exactly the top row and
      its halfSpacing surface pressure is rho |g| d0/2 there;
    - nonzero divU (two top rows Dirichlet): p = rho g (H - z)
      + A cos(pi x/L) cos(pi z/(2 H)) (even across each wall, so the
      mirrors' Neumann rule holds), with divU = dt lap(p)/rho from the
      exact Laplacian: the solution equals p within 0.1% of |p| and within
      1.5% of the perturbation (L2), for both solvers, which agree to 1e-6.

    Prints one line "PASS: ..." or "FAIL: ..." per check; exit status 0 when
    all pass, 1 otherwise.

\*---------------------------------------------------------------------------*/

#include "SPHKernel.H"
#include <omp.h>
#include "cellList.H"
#include "neighbourList.H"
#include "mirrorParticles.H"
#include "wallGeometry.H"
#include "sphOperators.H"
#include "ppeAssembler.H"
#include "ppeSolver.H"
#include "ppeSystemWriter.H"
#include "freeSurfaceDetector.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"
#include "isphTestTools.H"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

using namespace Foam;
using namespace Foam::isphTest;

//- L2 norm of a - b over the norm of b
static scalar relL2(const scalarField& a, const scalarField& b)
{
    return std::sqrt(sum(sqr(a - b))/max(sum(sqr(b)), VSMALL));
}


//- Mirrors, cell list and neighbour list of particles at rest
static void findNeighbours
(
    const wallGeometry& walls,
    const UList<vector>& r,
    const SPHKernel& kernel,
    const vector& g,
    const scalar rho,
    mirrorParticles& mirrors,
    cellList& cells,
    neighbourList& nl
)
{
    const vectorField U(r.size(), Zero);
    mirrors.generate(walls, r, U, g, rho, kernel.support());
    cells.build(r, mirrors.position(), kernel.support());
    nl.build(r, mirrors, walls, kernel, cells);
}


//- A straight no-slip wall from a to b
static wallGeometry straightWall(const point& a, const point& b)
{
    OStringStream spec;
    spec<< "wall { points (" << a << ' ' << b << "); condition noSlip; }";
    return wallGeometry(dictionary(IStringStream(spec.str())()));
}


//- A block of water n by n particles, its lower left corner at the origin
static List<vector> waterBlock(const scalar d0, const label n)
{
    List<vector> r;
    for (label k = 0; k < n; ++k)
    {
        for (label i = 0; i < n; ++i)
        {
            r.append(vector((i + 0.5)*d0, 0, (k + 0.5)*d0));
        }
    }
    return r;
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    const scalar pi = constant::mathematical::pi;
    const scalar d0 = 0.01;
    const scalar rho = 1000;
    const vector g(0, 0, -9.81);
    const scalar m = rho*d0*d0;
    const scalar V = d0*d0;
    const scalar dt = 1e-3;

    const label ni = 40, nk = 30;
    const scalar L = ni*d0;
    const scalar H = nk*d0;

    const dictionary kernelDict(IStringStream("type cubicBSpline; hByD0 1.3;")());
    autoPtr<SPHKernel> kPtr(SPHKernel::New(kernelDict, d0));
    const SPHKernel& kernel = kPtr();
    const scalar eta2 = sqr(0.1*kernel.h());

    const wallGeometry walls
    (
        dictionary
        (
            IStringStream
            (
                "tank { points ((0 0 0.5) (0 0 0) (0.4 0 0) (0.4 0 0.5));"
                " condition noSlip; }"
            )()
        )
    );

    // Lattice, top row on the free surface
    List<vector> r(ni*nk);
    labelList flags(ni*nk, 0);
    for (label k = 0; k < nk; ++k)
    {
        for (label i = 0; i < ni; ++i)
        {
            r[i + ni*k] = vector((i + 0.5)*d0, 0, (k + 0.5)*d0);
            flags[i + ni*k] = (k == nk - 1) ? 1 : 0;
        }
    }
    const label n = r.size();

    mirrorParticles mirrors;
    cellList cells;
    neighbourList nl;
    findNeighbours(walls, r, kernel, g, rho, mirrors, cells, nl);

    Info<< n << " particles, " << mirrors.size() << " mirrors, "
        << nl.nPairs() << " pairs" << endl;

    // Exact hydrostatic pressure
    scalarField pExact(n);
    forAll(r, i)
    {
        pExact[i] = rho*mag(g)*(H - r[i].z());
    }

    const dictionary bicgDict
    (
        IStringStream("solver BiCGStabILU; tolerance 1e-10; maxIter 1000;")()
    );
    const dictionary luDict
    (
        IStringStream("solver sparseLU; tolerance 1e-10;")()
    );
    autoPtr<ppeSolver> bicg(ppeSolver::New(bicgDict));
    autoPtr<ppeSolver> lu(ppeSolver::New(luDict));

    check
    (
        bicg->type() == "BiCGStabILU" && lu->type() == "sparseLU"
     && bicg->tolerance() == 1e-10,
        "solvers selected: " + bicg->type() + ", " + lu->type()
    );

    // ------------------------------------------------------------------ //
    // Hydrostatic
    // ------------------------------------------------------------------ //

    const scalarField divU0(n, Zero);
    const scalarField pOld0(n, Zero);
    const scalarField pSurface(pExact);

    ppeAssembler A;
    A.assemble(nl, mirrors, flags, divU0, dt, m, rho, eta2, pOld0, pSurface);

    const label nRows = A.nRows();
    check
    (
        nRows == n - ni && A.outer().size() == nRows + 1
     && A.rhs().size() == nRows && A.x0().size() == nRows,
        "nRows = " + std::to_string(nRows) + " = particles below the surface"
    );

    // The system as ppeSystemWriter writes it reads back to the bit
    {
        const std::string file("Test-ppe_system.bin");
        ppeSystemWriter::write(file, A);
        std::ifstream is(file, std::ios::binary);
        char magic[8];
        int32_t sizes[2];
        is.read(magic, 8);
        is.read(reinterpret_cast<char*>(sizes), sizeof sizes);
        const label nnz = A.nNonZeros();
        List<label> outer(sizes[0] + 1), inner(max(sizes[1], 0));
        scalarField values(inner.size()), rhs(sizes[0]), x0(sizes[0]);
        auto get = [&is](void* p, const label bytes)
        {
            is.read(static_cast<char*>(p), bytes);
        };
        get(outer.data(), sizeof(label)*outer.size());
        get(inner.data(), sizeof(label)*inner.size());
        get(values.data(), sizeof(scalar)*values.size());
        get(rhs.data(), sizeof(scalar)*rhs.size());
        get(x0.data(), sizeof(scalar)*x0.size());
        const bool complete = bool(is) && is.peek() == EOF;
        std::remove(file.c_str());
        check
        (
            std::string(magic, 8) == "ISPHPPE1" && sizes[0] == nRows
         && sizes[1] == nnz && complete && outer == A.outer()
         && inner == A.inner() && values == A.values() && rhs == A.rhs()
         && x0 == A.x0(),
            "ppeSystemWriter: " + std::to_string(nRows) + " rows, "
          + std::to_string(nnz) + " non-zeros written and read back"
        );
    }

    // A right-side-only assembly after the mirrors' pressure offsets
    // change (a coupled body's trial acceleration, here a wall accelerated
    // as if g were 1.7 g) gives the right side of a full assembly with the
    // new offsets, to round-off, and leaves the matrix alone
    {
        ppeAssembler B;
        B.assemble
        (
            nl, mirrors, flags, divU0, dt, m, rho, eta2, pOld0, pSurface
        );
        const scalarField rhs0(B.rhs());
        const scalarField values0(B.values());
        mirrors.updatePressureOffsets(walls, r, 1.7*g, rho);
        B.assemble
        (
            nl, mirrors, flags, divU0, dt, m, rho, eta2, pOld0, pSurface, true
        );
        ppeAssembler C;
        C.assemble
        (
            nl, mirrors, flags, divU0, dt, m, rho, eta2, pOld0, pSurface
        );
        scalar maxDiff = 0, maxRhs = 0, maxChange = 0;
        forAll(C.rhs(), row)
        {
            maxDiff = max(maxDiff, mag(B.rhs()[row] - C.rhs()[row]));
            maxRhs = max(maxRhs, mag(C.rhs()[row]));
            maxChange = max(maxChange, mag(C.rhs()[row] - rhs0[row]));
        }
        bool sameMatrix = B.values().size() == values0.size();
        for (label q = 0; sameMatrix && q < values0.size(); ++q)
        {
            sameMatrix = B.values()[q] == values0[q];
        }
        mirrors.updatePressureOffsets(walls, r, g, rho);
        check
        (
            sameMatrix && maxChange > 0.1*maxRhs && maxDiff < 1e-13*maxRhs,
            "right side only: |b - b_full| = " + num(maxDiff/maxRhs)
          + " of max |b| (the offsets moved it by "
          + num(maxChange/maxRhs) + "), matrix kept"
        );
    }

    // Matrix structure
    {
        label nBadOrder = 0, nBadRange = 0, nBadDiag = 0, nBadSum = 0;
        label nBadRow = 0, nBadRhs = 0;
        scalar maxRowSum = 0;
        const labelUList& outer = A.outer();
        const labelUList& inner = A.inner();
        const scalarField& val = A.values();
        const labelUList& rowOf = A.rowOf();

        check
        (
            outer[0] == 0 && outer[nRows] == A.nNonZeros()
         && inner.size() == A.nNonZeros() && val.size() == A.nNonZeros(),
            "compressed rows: outer[0] = 0, outer[nRows] = nnz = "
          + std::to_string(A.nNonZeros())
        );

        for (label i = 0; i < n; ++i)
        {
            const label row = rowOf[i];
            if ((row < 0) != bool(flags[i])) ++nBadRow;
            if (row < 0) continue;

            bool touchesSurface = false;
            scalar rhsMirror = 0;
            scalar rhsSurface = 0;
            for (const label p : nl.pairs(i))
            {
                label j = nl.j(p);
                const scalar a = isph::laplacianCoeff
                (
                    m, rho, rho, nl.rij(i, p), nl.gradW(i, p), eta2
                );
                if (nl.isMirror(j))
                {
                    rhsMirror -= a*mirrors.pOffset()[j - n];
                    j = mirrors.source()[j - n];
                }
                if (flags[j])
                {
                    touchesSurface = true;
                    rhsSurface -= a*pSurface[j];
                }
            }

            scalar diag = 0, rowSum = 0;
            for (label q = outer[row]; q < outer[row + 1]; ++q)
            {
                if (inner[q] < 0 || inner[q] >= nRows) ++nBadRange;
                if (q > outer[row] && inner[q - 1] >= inner[q]) ++nBadOrder;
                if (inner[q] == row) diag = val[q];
                rowSum += val[q];
            }
            if (!(diag > 0)) ++nBadDiag;
            if (!touchesSurface)
            {
                maxRowSum = max(maxRowSum, std::abs(rowSum)/diag);
                if (std::abs(rowSum) > 1e-12*diag) ++nBadSum;
            }
            const scalar b = rhsMirror + rhsSurface;
            if (std::abs(A.rhs()[row] - b) > 1e-10*max(std::abs(b), 1.0))
            {
                ++nBadRhs;
            }
        }

        check
        (
            nBadRow == 0,
            "rowOf: -1 exactly at the surface particles ("
          + std::to_string(nBadRow) + " wrong)"
        );
        check
        (
            nBadOrder == 0 && nBadRange == 0,
            "every row has sorted unique columns in [0, nRows): "
          + std::to_string(nBadOrder) + " out of order, "
          + std::to_string(nBadRange) + " out of range"
        );
        check
        (
            nBadDiag == 0,
            "positive diagonal in every row (" + std::to_string(nBadDiag)
          + " not)"
        );
        check
        (
            nBadSum == 0,
            "zero row sums away from the surface (Neumann mirrors in the "
            "source columns): max |sum|/diag " + num(maxRowSum)
        );
        check
        (
            nBadRhs == 0,
            "rhs = -divU/dt - sum a_im pOffset_m - sum a_is pSurface_s ("
          + std::to_string(nBadRhs) + " rows differ)"
        );

        // Symmetric: a mirror of j seen by i lies as far from i as the
        // mirror of i seen by j from j (flat walls), and the mirrors of i
        // seen by i add to the diagonal
        scalar maxAsym = 0;
        label nPairs = 0;
        for (label row = 0; row < nRows; ++row)
        {
            for (label q = outer[row]; q < outer[row + 1]; ++q)
            {
                const label col = inner[q];
                if (col == row) continue;
                scalar aT = 0;
                bool found = false;
                for (label qq = outer[col]; qq < outer[col + 1]; ++qq)
                {
                    if (inner[qq] == row) { aT = val[qq]; found = true; }
                }
                ++nPairs;
                maxAsym = max
                (
                    maxAsym,
                    found ? std::abs(aT - val[q])/std::abs(val[q]) : GREAT
                );
            }
        }
        check
        (
            nPairs > 0 && maxAsym <= 1e-14,
            "matrix symmetric: max |a_ji - a_ij|/|a_ij| " + num(maxAsym)
          + " over " + std::to_string(nPairs) + " off-diagonal entries"
            " (1e-14)"
        );
    }

    // Solve with both solvers
    scalarField xB(nRows, Zero), xL(nRows, Zero);
    const ppeSolver::performance perfB = bicg->solve(A, xB);
    const ppeSolver::performance perfL = lu->solve(A, xL);

    scalarField pB(n, Zero), pL(n, Zero);
    A.scatter(xB, pSurface, pB);
    A.scatter(xL, pSurface, pL);

    check
    (
        perfB.converged && perfB.residual <= 1e-10 && perfB.iterations > 2,
        "BiCGStabILU converged: " + std::to_string(perfB.iterations)
      + " iterations, residual " + num(perfB.residual)
    );
    check
    (
        perfL.converged && perfL.residual <= 1e-10 && perfL.iterations == 1,
        "sparseLU converged: residual " + num(perfL.residual)
    );

    {
        const scalar eB = relL2(pB, pExact);
        const scalar eL = relL2(pL, pExact);
        scalar maxRel = 0;
        forAll(pL, i)
        {
            maxRel = max(maxRel, std::abs(pL[i] - pExact[i])/pExact[i]);
        }
        // The second row's support is cut by the free surface: eq. (14)
        // of a linear p is not 0 there, and the column below is offset by
        // 0.124 rho g d0 (0.70% L2 with 30 rows; 1% allowed)
        check
        (
            eB < 1e-2,
            "hydrostatic, top row Dirichlet: BiCGStabILU p = rho g (H - z)"
            " within 1% (L2): " + num(100*eB) + "%"
        );
        check
        (
            eL < 1e-2,
            "hydrostatic, top row Dirichlet: sparseLU p = rho g (H - z)"
            " within 1% (L2): " + num(100*eL) + "% (max pointwise "
          + num(100*maxRel) + "%)"
        );

        // Below the third row the error is a constant: grad p exact
        scalar offMin = GREAT, offMax = -GREAT;
        for (label i = 0; i < ni*(nk - 3); ++i)
        {
            offMin = min(offMin, pL[i] - pExact[i]);
            offMax = max(offMax, pL[i] - pExact[i]);
        }
        const scalar unit = rho*mag(g)*d0;
        check
        (
            (offMax - offMin) < 1e-3*unit && std::abs(offMax) < 0.2*unit,
            "hydrostatic, top row Dirichlet: below the third row"
            " p - rho g (H - z) is a constant " + num(offMax/unit)
          + " rho g d0 (spread " + num((offMax - offMin)/unit)
          + " < 1e-3, |offset| < 0.2)"
        );
        check
        (
            relL2(pB, pL) < 1e-6,
            "BiCGStabILU and sparseLU agree to 1e-6: " + num(relL2(pB, pL))
        );

        bool surfaceOk = true;
        forAll(flags, i)
        {
            if (flags[i] && pL[i] != pSurface[i]) surfaceOk = false;
        }
        check(surfaceOk, "scatter sets p = pSurface at the surface particles");
    }

    // Error profile near the surface (single surface row): the largest
    // |p - exact| of each of the 7 rows below the surface row is 0.13
    // rho g d0 in the first (support cut by the surface), the constant
    // offset 0.1236 rho g d0 below
    {
        std::string rows;
        scalar eFirst = 0, eBelowMin = GREAT, eBelowMax = 0;
        for (label k = nk - 2; k >= nk - 8; --k)
        {
            scalar e = 0;
            for (label i = 0; i < ni; ++i)
            {
                e = max(e, std::abs(pL[i + ni*k] - pExact[i + ni*k]));
            }
            e /= rho*mag(g)*d0;
            rows += " " + num(e);
            if (k == nk - 2)
            {
                eFirst = e;
            }
            else
            {
                eBelowMin = min(eBelowMin, e);
                eBelowMax = max(eBelowMax, e);
            }
        }
        check
        (
            eFirst <= 0.14 && eBelowMin >= 0.12 && eBelowMax <= 0.125,
            "hydrostatic, one surface row: max |p - exact|/(rho g d0) per row"
            " below the surface:" + rows + " (first row <= 0.14, the others"
            " in [0.12, 0.125])"
        );
    }

    // Two Dirichlet rows: every unknown has a complete support (fluid,
    // mirrors, surface), so the linear pressure solves the discrete system
    labelList flags2(flags);
    for (label i = 0; i < ni; ++i) flags2[i + ni*(nk - 2)] = 1;
    {
        ppeAssembler A2;
        A2.assemble(nl, mirrors, flags2, divU0, dt, m, rho, eta2, pOld0, pSurface);
        scalarField xb(A2.nRows(), Zero), xl(A2.nRows(), Zero);
        const ppeSolver::performance pb = bicg->solve(A2, xb);
        const ppeSolver::performance pl = lu->solve(A2, xl);
        scalarField p1(n), p2(n);
        A2.scatter(xb, pSurface, p1);
        A2.scatter(xl, pSurface, p2);
        check
        (
            A2.nRows() == n - 2*ni && pb.converged && pl.converged
         && relL2(p1, pExact) < 1e-8 && relL2(p2, pExact) < 1e-8,
            "hydrostatic, two Dirichlet rows (complete supports): p exact to"
            " 1e-8 (L2): BiCGStabILU " + num(relL2(p1, pExact))
          + ", sparseLU " + num(relL2(p2, pExact))
        );
    }

    // BoomerAMG keeps its hierarchy: set up on one matrix, it serves the
    // next one, whose row set differs (a second surface row), through the
    // rows' keys, and both solves match sparseLU, with either Krylov method
    for (const word krylov : {"GMRES", "BiCGStab"})
    {
        const dictionary amgDict
        (
            IStringStream
            (
                "solver BoomerAMG; tolerance 1e-10; reuse 5; krylov "
              + krylov + ";"
            )()
        );
        autoPtr<ppeSolver> amg(ppeSolver::New(amgDict));

        scalarField x1(nRows, Zero), xl1(nRows, Zero);
        const ppeSolver::performance p1 = amg->solve(A, x1);
        lu->solve(A, xl1);

        ppeAssembler A2;
        A2.assemble(nl, mirrors, flags2, divU0, dt, m, rho, eta2, pOld0, pSurface);
        scalarField x2(A2.nRows(), Zero), xl2(A2.nRows(), Zero);
        const ppeSolver::performance p2 = amg->solve(A2, x2);
        lu->solve(A2, xl2);

        check
        (
            p1.converged && p1.setups == 1 && p2.converged && p2.setups == 0
         && relL2(x1, xl1) < 1e-8 && relL2(x2, xl2) < 1e-8
         && p2.iterations <= 3*max(p1.iterations, label(1)),
            "BoomerAMG (" + krylov + ") reuse: first solve "
          + std::to_string(p1.iterations)
          + " iterations (1 setup), second on another row set "
          + std::to_string(p2.iterations) + " iterations ("
          + std::to_string(p2.setups) + " setups); against sparseLU "
          + num(relL2(x1, xl1)) + ", " + num(relL2(x2, xl2)) + " (1e-8)"
        );
    }

    // Warm start from the exact discrete answer
    {
        ppeAssembler A2;
        A2.assemble(nl, mirrors, flags, divU0, dt, m, rho, eta2, pL, pSurface);
        bool x0Ok = true;
        for (label i = 0; i < n; ++i)
        {
            if (A2.rowOf()[i] >= 0 && A2.x0()[A2.rowOf()[i]] != pL[i])
            {
                x0Ok = false;
            }
        }
        check(x0Ok, "x0 = pOld of the row's particle (warm start)");

        scalarField x(nRows, Zero);
        const ppeSolver::performance perf = bicg->solve(A2, x);
        scalarField p(n);
        A2.scatter(x, pSurface, p);
        check
        (
            perf.converged && perf.iterations <= 2 && relL2(p, pL) < 1e-9,
            "BiCGStabILU warm-started from the answer: "
          + std::to_string(perf.iterations) + " iterations (<= 2), change "
          + num(relL2(p, pL))
        );
    }

    // The free-surface detector on the same particles
    {
        freeSurfaceDetector fs(dictionary(IStringStream("")()));
        labelList detected;
        const label nSurf = fs.detect(nl, V, kernel.W(0), d0, r, detected);
        label nDiff = 0;
        forAll(flags, i)
        {
            if (detected[i] != flags[i]) ++nDiff;
        }
        check
        (
            nSurf == ni && nDiff == 0,
            "freeSurfaceDetector (defaults) flags exactly the top row: "
          + std::to_string(nSurf) + " flagged, " + std::to_string(nDiff)
          + " differ"
        );

        scalarField ps;
        fs.surfacePressure(detected, g, rho, d0, ps);
        scalar err = 0;
        forAll(ps, i)
        {
            if (detected[i])
            {
                err = max(err, std::abs(ps[i] - 0.5*rho*mag(g)*d0)/(0.5*rho*mag(g)*d0));
            }
        }
        check
        (
            err < 1e-6,
            "surfacePressure halfSpacing = rho |g| d0/2 = exact at the top"
            " row: relative error " + num(err)
        );

        // The paper's literal choices: the printed symmetry measure (the
        // scalar sum of x_ij + z_ij, eq. 18) and p = 0 at the surface
        freeSurfaceDetector fsPaper
        (
            dictionary
            (
                IStringStream
                (
                    "symmetryMeasure printed; surfacePressure zero;"
                )()
            )
        );
        labelList detectedPaper;
        const label nSurfPaper =
            fsPaper.detect(nl, V, kernel.W(0), d0, r, detectedPaper);
        label nDiffPaper = 0;
        forAll(flags, i)
        {
            if (detectedPaper[i] != flags[i]) ++nDiffPaper;
        }
        check
        (
            nSurfPaper == ni && nDiffPaper == 0,
            "freeSurfaceDetector (symmetryMeasure printed) flags exactly the"
            " top row: " + std::to_string(nSurfPaper) + " flagged, "
          + std::to_string(nDiffPaper) + " differ"
        );

        scalarField psZero;
        fsPaper.surfacePressure(detectedPaper, g, rho, d0, psZero);
        scalar maxZero = 0;
        forAll(psZero, i)
        {
            if (detectedPaper[i])
            {
                maxZero = max(maxZero, std::abs(psZero[i]));
            }
        }
        check
        (
            maxZero == 0,
            "surfacePressure zero: p = 0 at the top row, largest |p| "
          + num(maxZero)
        );
    }

    // A droplet lying on a wall: one particle 0.1 d0 over a bed, whose
    // only fluid neighbour is the corner of a block of water at the edge of
    // its support (so it is connected to the block's surface).  Its image
    // right under it makes its neighbourhood symmetric and its number
    // density with the mirrors complete; only isolatedThreshold (the
    // fluid-only number density) or sparseFluidFraction (two fluid
    // particles in its support) makes it a surface particle
    {
        const wallGeometry bed(straightWall(point(-1, 0, 0), point(1, 0, 0)));
        List<vector> rd(waterBlock(d0, 6));
        const label iDrop = rd.size();
        rd.append(vector(5.5*d0 + 1.95*kernel.h(), 0, 0.1*d0));

        mirrorParticles md;
        cellList cd;
        neighbourList nld;
        findNeighbours(bed, rd, kernel, g, rho, md, cd, nld);

        labelList fDefault, fOff;
        freeSurfaceDetector fs(dictionary(IStringStream("")()));
        fs.detect(nld, V, kernel.W(0), d0, rd, fDefault);
        const scalar ndDrop = fs.numberDensity()[iDrop];
        const scalar ndAllDrop = fs.numberDensityAll()[iDrop];
        freeSurfaceDetector fsOff
        (
            dictionary
            (
                IStringStream("isolatedThreshold 0; sparseFluidFraction 0;")()
            )
        );
        fsOff.detect(nld, V, kernel.W(0), d0, rd, fOff);
        check
        (
            fDefault[iDrop] == 2 && fOff[iDrop] == 0 && ndDrop < 0.35 && ndAllDrop > 0.45,
            "a droplet on a wall (number density " + num(ndDrop)
          + ", with its image " + num(ndAllDrop) + ") is a sparse surface"
            " particle (flag 2) by isolatedThreshold (without it: "
          + std::to_string(fOff[iDrop]) + ")"
        );
    }

    // A pair of spray particles 0.3 h apart, far from any wall, whose only
    // other neighbour is the corner of a block of water at the edge of
    // their support: their number density (about 0.51) passes
    // sparseThreshold and their symmetry measure (about 0.09) is below
    // symmetryThreshold, so only sparseFluidFraction (three fluid
    // particles in the support, fewer than 0.25 of 21; the default) or
    // sparseNeighbours 6 (off by default) makes them surface particles
    {
        const wallGeometry farWall
        (
            straightWall(point(-1, 0, -1), point(1, 0, -1))
        );
        List<vector> rs(waterBlock(d0, 6));
        const point corner(5.5*d0, 0, 5.5*d0);
        const label iPair = rs.size();
        rs.append(corner + vector(1.93*kernel.h(), 0, 0));
        rs.append(rs[iPair] + vector(-0.06, 0, -0.29)*kernel.h());

        mirrorParticles ms;
        cellList cs;
        neighbourList nls;
        findNeighbours(farWall, rs, kernel, g, rho, ms, cs, nls);

        labelList fDefault, fCount, fOff;
        freeSurfaceDetector fs
        (
            dictionary(IStringStream("sparseFluidFraction 0.25;")())
        );
        fs.detect(nls, V, kernel.W(0), d0, rs, fDefault);
        freeSurfaceDetector fsCount
        (
            dictionary
            (
                IStringStream("sparseFluidFraction 0; sparseNeighbours 6;")()
            )
        );
        fsCount.detect(nls, V, kernel.W(0), d0, rs, fCount);
        const scalar ndPair = fs.numberDensityAll()[iPair];
        const scalar sPair = mag(fs.symmetryVector()[iPair]);
        freeSurfaceDetector fsOff
        (
            dictionary(IStringStream("sparseFluidFraction 0;")())
        );
        fsOff.detect(nls, V, kernel.W(0), d0, rs, fOff);
        check
        (
            fDefault[iPair] == 2 && fDefault[iPair + 1] == 2
         && fCount[iPair] == 1 && fCount[iPair + 1] == 1
         && fOff[iPair] == 0 && ndPair > 0.45 && sPair < 0.1,
            "a pair of spray particles 0.3 h apart (number density "
          + num(ndPair) + ", symmetry measure " + num(sPair)
          + ") are sparse surface particles (flag 2) by"
            " sparseFluidFraction 0.25, and surface ones by sparseNeighbours 6"
            " (without either: "
          + std::to_string(fOff[iPair]) + ")"
        );
    }

    // A clumped crest: the top row of a block of water lowered to 0.8 d0
    // over the row below, and one more particle 0.43 d0 beside one of its
    // particles (a leading crest's top row squeezed by the flow).  The
    // pair's number density is that of the interior, above
    // numberDensityThreshold, although nothing lies above them; the scan
    // region (the default) makes them surface particles, the number
    // density test alone (scanRegion off) inner ones with an interior
    // pressure at the surface
    {
        const wallGeometry bed(straightWall(point(-1, 0, 0), point(1, 0, 0)));
        List<vector> rc(waterBlock(d0, 10));
        for (vector& ri : rc)
        {
            if (ri.z() > 9*d0)
            {
                ri.z() -= 0.2*d0;
            }
        }
        const label iTop = 9*10 + 4;
        const label iClump = rc.size();
        rc.append(rc[iTop] + vector(0.43*d0, 0, 0));

        mirrorParticles mc;
        cellList cc;
        neighbourList nlc;
        findNeighbours(bed, rc, kernel, g, rho, mc, cc, nlc);

        labelList fDefault, fOff;
        freeSurfaceDetector fs(dictionary(IStringStream("")()));
        fs.detect(nlc, V, kernel.W(0), d0, rc, fDefault);
        freeSurfaceDetector fsOff
        (
            dictionary(IStringStream("scanRegion no;")())
        );
        fsOff.detect(nlc, V, kernel.W(0), d0, rc, fOff);
        const scalar nd = min
        (
            fs.numberDensity()[iTop], fs.numberDensity()[iClump]
        );
        label nTopRow = 0, nBelow = 0;
        forAll(rc, i)
        {
            if (rc[i].z() > 8.9*d0)
            {
                nTopRow += (fDefault[i] != 0);
            }
            else if (rc[i].z() < 7.9*d0)
            {
                nBelow += (fDefault[i] != 0 && rc[i].x() > 1.5*d0
                    && rc[i].x() < 8.5*d0);
            }
        }
        check
        (
            nd >= 0.9 && fDefault[iTop] == 1 && fDefault[iClump] == 1
         && fOff[iTop] == 0 && fOff[iClump] == 0 && nTopRow == 11
         && nBelow == 0,
            "a clumped crest pair (number density " + num(nd)
          + " >= 0.9) are surface particles by the scan region, with all "
            "11 of the top row (" + std::to_string(nTopRow) + ") and none "
            "of the water two rows below and more (" + std::to_string(nBelow)
          + "); by the number density alone: "
          + std::to_string(fOff[iTop]) + ", " + std::to_string(fOff[iClump])
        );
    }

    // ------------------------------------------------------------------ //
    // Nonzero divU
    // ------------------------------------------------------------------ //
    {
        const scalar Amp = 200;
        const scalar kx = pi/L, kz = pi/(2*H);
        scalarField pEx(n), q(n), divU(n);
        forAll(r, i)
        {
            const scalar x = r[i].x(), z = r[i].z();
            q[i] = Amp*std::cos(kx*x)*std::cos(kz*z);
            pEx[i] = pExact[i] + q[i];
            // div(grad p/rho) = lap(q)/rho = divU/dt
            divU[i] = -dt*(sqr(kx) + sqr(kz))*q[i]/rho;
        }

        ppeAssembler A3;
        A3.assemble(nl, mirrors, flags2, divU, dt, m, rho, eta2, pOld0, pEx);

        scalarField xb(A3.nRows(), Zero), xl(A3.nRows(), Zero);
        const ppeSolver::performance pb = bicg->solve(A3, xb);
        const ppeSolver::performance pl = lu->solve(A3, xl);
        scalarField p1(n), p2(n);
        A3.scatter(xb, pEx, p1);
        A3.scatter(xl, pEx, p2);

        const scalar e1 = relL2(p1, pEx);
        const scalar e2 = relL2(p2, pEx);
        const scalar eq1 = std::sqrt(sum(sqr(p1 - pEx))/sum(sqr(q)));
        const scalar eq2 = std::sqrt(sum(sqr(p2 - pEx))/sum(sqr(q)));
        check
        (
            pb.converged && pl.converged && e1 < 1e-3 && e2 < 1e-3,
            "divU != 0 (two Dirichlet rows): p = rho g (H - z) + A cos(pi x/L)"
            " cos(pi z/2H) within 0.1% (L2): BiCGStabILU " + num(100*e1) + "%, sparseLU "
          + num(100*e2) + "%"
        );
        check
        (
            eq1 < 0.015 && eq2 < 0.015,
            "divU != 0: error within 1.5% of the perturbation A cos cos (L2): "
          + num(100*eq1) + "%, " + num(100*eq2) + "%"
        );
        check
        (
            relL2(p1, p2) < 1e-6,
            "divU != 0: solvers agree to 1e-6: " + num(relL2(p1, p2))
        );
    }

    // ------------------------------------------------------------------ //
    // GAMG (aggregation multigrid) against sparseLU
    // ------------------------------------------------------------------ //
    {
        const dictionary gamgDict
        (
            IStringStream("solver GAMG; tolerance 1e-10; maxIter 200;")()
        );
        autoPtr<ppeSolver> gamg(ppeSolver::New(gamgDict));

        // the 40 x 30 tank: one level above the coarsest, serial loops
        ppeAssembler A4;
        A4.assemble(nl, mirrors, flags, divU0, dt, m, rho, eta2, pOld0, pSurface);
        scalarField xg(A4.nRows(), Zero), xl(A4.nRows(), Zero);
        const ppeSolver::performance pg = gamg->solve(A4, xg);
        lu->solve(A4, xl);
        check
        (
            gamg->type() == "GAMG" && pg.converged && pg.setups == 1
         && relL2(xg, xl) < 1e-8 && pg.iterations <= 25,
            "GAMG, 40 x 30 tank: " + std::to_string(pg.iterations)
          + " iterations (<= 25), against sparseLU " + num(relL2(xg, xl))
          + " (1e-8)"
        );

        // A 160 x 120 tank (19,200 particles): several levels, threaded
        // loops; the same answer on one thread and on all (the blocks, and
        // so the aggregates, differ)
        const scalar d1 = 0.4/160;
        autoPtr<SPHKernel> k1(SPHKernel::New(kernelDict, d1));
        const label nx = 160, nz = 120;
        List<vector> rb(nx*nz);
        labelList fb(nx*nz, 0);
        scalarField pb(nx*nz);
        const scalar Hb = nz*d1;
        for (label k = 0; k < nz; ++k)
        {
            for (label i = 0; i < nx; ++i)
            {
                rb[i + nx*k] = vector((i + 0.5)*d1, 0, (k + 0.5)*d1);
                fb[i + nx*k] = (k >= nz - 2) ? 1 : 0;
                pb[i + nx*k] = rho*mag(g)*(Hb - (k + 0.5)*d1);
            }
        }
        mirrorParticles mb;
        cellList cb;
        neighbourList nlb;
        findNeighbours(walls, rb, k1(), g, rho, mb, cb, nlb);
        const scalarField zero(rb.size(), Zero);
        ppeAssembler Ab;
        Ab.assemble
        (
            nlb, mb, fb, zero, dt, rho*d1*d1, rho, sqr(0.1*k1->h()), zero, pb
        );

        scalarField xlb(Ab.nRows(), Zero);
        lu->solve(Ab, xlb);
        scalarField pLU(rb.size());
        Ab.scatter(xlb, pb, pLU);

        const label nThreads = omp_get_max_threads();
        label defaultIterations = 0;    // on all threads, for the next check
        for (const label t : {label(1), nThreads})
        {
            omp_set_num_threads(t);
            autoPtr<ppeSolver> g2(ppeSolver::New(gamgDict));
            scalarField x(Ab.nRows(), Zero);
            const ppeSolver::performance perf = g2->solve(Ab, x);
            defaultIterations = perf.iterations;
            scalarField p(rb.size());
            Ab.scatter(x, pb, p);
            check
            (
                perf.converged && relL2(x, xlb) < 1e-8
             && relL2(p, pb) < 1e-8 && perf.iterations <= 25,
                "GAMG, 160 x 120 tank (" + std::to_string(Ab.nRows())
              + " rows) on " + std::to_string(t) + " thread(s): "
              + std::to_string(perf.iterations) + " iterations (<= 25),"
                " against sparseLU " + num(relL2(x, xlb)) + ", against"
                " rho g (H - z) " + num(relL2(p, pb)) + " (1e-8)"
            );
        }
        omp_set_num_threads(nThreads);

        // The K-cycle on every coarse level (kCycleMinRows 0): the
        // default keeps it to the first coarse level here (the second has
        // fewer than 5,000 rows), so this takes fewer iterations
        {
            const dictionary kDict
            (
                IStringStream
                (
                    "solver GAMG; tolerance 1e-10; maxIter 200;"
                    " kCycleMinRows 0;"
                )()
            );
            autoPtr<ppeSolver> gk(ppeSolver::New(kDict));
            scalarField xk(Ab.nRows(), Zero);
            const ppeSolver::performance pk = gk->solve(Ab, xk);
            check
            (
                pk.converged && relL2(xk, xlb) < 1e-8
             && pk.iterations < defaultIterations,
                "GAMG, 160 x 120 tank, kCycleMinRows 0: "
              + std::to_string(pk.iterations) + " iterations (default "
              + std::to_string(defaultIterations) + "), against"
                " sparseLU " + num(relL2(xk, xlb)) + " (1e-8)"
            );
        }
    }

    return summary();
}


// ************************************************************************* //
