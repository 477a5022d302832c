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
-------------------------------------------------------------------------------
Function
    Foam::preconditionedGMRES

Description
    Restarted, right-preconditioned GMRES(m) (Saad & Schultz 1986) for
    A x = b, stopped at |b - A x| <= tolerance |b|: one product with A and
    one with the preconditioner M ~ A^-1 per iteration (BiCGStab takes two
    of each), modified Gram-Schmidt, Givens rotations.  The Krylov basis is
    kept (m + 1 vectors); the correction x += M (V y) of a cycle costs one
    more application of M.  Flexible GMRES (Saad 1993; flexible = true)
    keeps z_k = M v_k as well (m more vectors) and corrects x += Z y, so M
    may change from one iteration to the next (a K-cycle, an inner
    iteration).  It keeps z_k in single precision, rounded before the
    product A z_k: the Arnoldi relation A Z = V H holds for the rounded
    vectors as for any other preconditioner, so the residual it reports
    is the true one, at half the memory of Z (a preconditioner of single
    precision, as GAMG's smoother, loses nothing by it).  A and M are
    callables as for preconditionedBiCGStab; the work vectors are the
    caller's (workspace).

SourceFiles
    preconditionedGMRES.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef preconditionedGMRES_H
#define preconditionedGMRES_H

#include "preconditionedBiCGStab.H"
#include "sizeWithHeadroom.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Work vectors of preconditionedGMRES
struct gmresWorkspace
{
    List<DynamicField<scalar>> V;
    List<DynamicList<float>> Z;
    DynamicField<scalar> w, z;
    List<scalar> H, cs, sn, g, y;

    void resize(const label n, const label m, const bool flexible)
    {
        V.setSize(m + 1);
        for (auto& v : V)
        {
            sizeWithHeadroom(v, n);
        }
        Z.setSize(flexible ? m : 0);
        for (auto& v : Z)
        {
            sizeWithHeadroom(v, n);
        }
        sizeWithHeadroom(w, n);
        sizeWithHeadroom(z, n);
        H.setSize((m + 1)*m);
        cs.setSize(m);
        sn.setSize(m);
        g.setSize(m + 1);
        y.setSize(m);
    }
};


template<class Multiply, class Precondition>
krylovResult preconditionedGMRES
(
    const Multiply& multiply,
    const Precondition& precondition,
    const label n,
    const scalar* b,
    scalar* x,
    const scalar tolerance,
    const label maxIter,
    const label m,
    gmresWorkspace& ws,
    const bool flexible = false
)
{
    using krylovDetail::dot;

    krylovResult res;
    ws.resize(n, m, flexible);
    scalar* w = ws.w.data();
    scalar* z = ws.z.data();
    auto H = [&ws, m](const label i, const label j) -> scalar&
    {
        return ws.H[i*m + j];
    };

    const scalar bNorm = krylovDetail::rhsNorm(n, b, x, res);
    if (bNorm == 0)
    {
        return res;
    }

    while (true)
    {
        // r = b - A x into V[0]
        scalar* v0 = ws.V[0].data();
        multiply(x, w);
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            v0[i] = b[i] - w[i];
        }
        const scalar beta = std::sqrt(dot(n, v0, v0));
        res.residual = beta/bNorm;
        if (!std::isfinite(res.residual))
        {
            return res;
        }
        if (res.residual <= tolerance)
        {
            res.converged = true;
            return res;
        }
        if (res.iterations >= maxIter)
        {
            return res;
        }

        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            v0[i] /= beta;
        }
        for (label k = 0; k <= m; ++k)
        {
            ws.g[k] = 0;
        }
        ws.g[0] = beta;

        label k = 0;
        bool done = false;
        for (; k < m && res.iterations < maxIter && !done; ++k)
        {
            ++res.iterations;

            precondition(ws.V[k].cdata(), z);
            if (flexible)
            {
                float* zk = ws.Z[k].data();
                #pragma omp parallel for schedule(static)
                for (label q = 0; q < n; ++q)
                {
                    zk[q] = float(z[q]);
                    z[q] = zk[q];
                }
            }
            multiply(z, w);

            // Modified Gram-Schmidt
            for (label i = 0; i <= k; ++i)
            {
                const scalar* vi = ws.V[i].cdata();
                const scalar hik = dot(n, w, vi);
                H(i, k) = hik;
                #pragma omp parallel for schedule(static)
                for (label q = 0; q < n; ++q)
                {
                    w[q] -= hik*vi[q];
                }
            }
            const scalar hNext = std::sqrt(dot(n, w, w));
            H(k + 1, k) = hNext;
            if (hNext > 0)
            {
                scalar* vNext = ws.V[k + 1].data();
                #pragma omp parallel for schedule(static)
                for (label q = 0; q < n; ++q)
                {
                    vNext[q] = w[q]/hNext;
                }
            }

            // Earlier rotations on column k, then a new one
            for (label i = 0; i < k; ++i)
            {
                const scalar a = H(i, k), c = H(i + 1, k);
                H(i, k) = ws.cs[i]*a + ws.sn[i]*c;
                H(i + 1, k) = -ws.sn[i]*a + ws.cs[i]*c;
            }
            const scalar a = H(k, k), c = H(k + 1, k);
            const scalar rr = std::sqrt(a*a + c*c);
            ws.cs[k] = (rr > 0) ? a/rr : 1;
            ws.sn[k] = (rr > 0) ? c/rr : 0;
            H(k, k) = rr;
            H(k + 1, k) = 0;
            ws.g[k + 1] = -ws.sn[k]*ws.g[k];
            ws.g[k] = ws.cs[k]*ws.g[k];

            res.residual = std::abs(ws.g[k + 1])/bNorm;
            done = (res.residual <= tolerance) || hNext == 0
                || !std::isfinite(res.residual);
        }

        // y = H^-1 g (upper triangular, k columns), x += M (V y), or
        // x += Z y when flexible
        for (label i = k - 1; i >= 0; --i)
        {
            scalar s = ws.g[i];
            for (label j = i + 1; j < k; ++j)
            {
                s -= H(i, j)*ws.y[j];
            }
            ws.y[i] = (H(i, i) != 0) ? s/H(i, i) : 0;
        }
        if (flexible)
        {
            #pragma omp parallel for schedule(static)
            for (label q = 0; q < n; ++q)
            {
                scalar s = 0;
                for (label j = 0; j < k; ++j)
                {
                    s += scalar(ws.Z[j][q])*ws.y[j];
                }
                x[q] += s;
            }
        }
        else
        {
            #pragma omp parallel for schedule(static)
            for (label q = 0; q < n; ++q)
            {
                scalar s = 0;
                for (label j = 0; j < k; ++j)
                {
                    s += ws.V[j][q]*ws.y[j];
                }
                w[q] = s;
            }
            precondition(w, z);
            #pragma omp parallel for schedule(static)
            for (label q = 0; q < n; ++q)
            {
                x[q] += z[q];
            }
        }

        if (!std::isfinite(res.residual))
        {
            return res;
        }
        // the loop's top recomputes the true residual and stops there
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
