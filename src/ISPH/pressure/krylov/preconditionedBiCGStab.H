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
    Foam::preconditionedBiCGStab

Description
    Right-preconditioned BiCGStab (van der Vorst 1992) for A x = b, stopped
    at |b - A x| <= tolerance |b| (the criterion of Eigen's and HYPRE's
    BiCGSTAB).  A and the preconditioner M ~ A^-1 are callables

        multiply(const scalar* x, scalar* y)    y = A x
        precondition(const scalar* r, scalar* z) z = M r

    Per iteration: two products with A, two with M.  Vector work is in
    OpenMP loops; the six work vectors are kept by the caller (workspace)
    so that a solve allocates nothing once the row count stops growing.

SourceFiles
    preconditionedBiCGStab.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef preconditionedBiCGStab_H
#define preconditionedBiCGStab_H

#include "DynamicField.H"
#include "fixedOrderSum.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Work vectors of preconditionedBiCGStab
struct bicgstabWorkspace
{
    DynamicField<scalar> r, rHat, p, v, pHat, s, sHat, t;

    void resize(const label n)
    {
        for (auto* f : {&r, &rHat, &p, &v, &pHat, &s, &sHat, &t})
        {
            f->setSize(n);
        }
    }
};


//- Outcome of a Krylov solve (preconditionedBiCGStab, preconditionedGMRES)
struct krylovResult
{
    label iterations = 0;
    scalar residual = 0;        // |b - A x|/|b|
    bool converged = false;
};


namespace krylovDetail
{

//- a.b in a fixed order: the same on any number of threads
inline scalar dot(const label n, const scalar* a, const scalar* b)
{
    return fixedOrderDot(n, a, b);
}

//- |b|; for b = 0 the answer x = 0, converged
inline scalar rhsNorm
(
    const label n,
    const scalar* b,
    scalar* x,
    krylovResult& res
)
{
    const scalar bNorm = std::sqrt(dot(n, b, b));
    if (bNorm == 0)
    {
        for (label i = 0; i < n; ++i)
        {
            x[i] = 0;
        }
        res.converged = true;
    }
    return bNorm;
}

} // End namespace krylovDetail


template<class Multiply, class Precondition>
krylovResult preconditionedBiCGStab
(
    const Multiply& multiply,
    const Precondition& precondition,
    const label n,
    const scalar* b,
    scalar* x,
    const scalar tolerance,
    const label maxIter,
    bicgstabWorkspace& w
)
{
    using krylovDetail::dot;

    krylovResult res;
    w.resize(n);
    scalar* r = w.r.data();
    scalar* rHat = w.rHat.data();
    scalar* p = w.p.data();
    scalar* v = w.v.data();
    scalar* pHat = w.pHat.data();
    scalar* s = w.s.data();
    scalar* sHat = w.sHat.data();
    scalar* t = w.t.data();

    const scalar bNorm = krylovDetail::rhsNorm(n, b, x, res);
    if (bNorm == 0)
    {
        return res;
    }

    multiply(x, r);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        r[i] = b[i] - r[i];
        rHat[i] = r[i];
        p[i] = 0;
        v[i] = 0;
    }

    res.residual = std::sqrt(dot(n, r, r))/bNorm;
    if (res.residual <= tolerance)
    {
        res.converged = true;
        return res;
    }

    scalar rho = 1, alpha = 1, omega = 1;
    while (res.iterations < maxIter)
    {
        ++res.iterations;

        const scalar rhoNew = dot(n, rHat, r);
        if (rhoNew == 0 || !std::isfinite(rhoNew))
        {
            break;      // breakdown: the caller sees converged = false
        }
        const scalar beta = (rhoNew/rho)*(alpha/omega);
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            p[i] = r[i] + beta*(p[i] - omega*v[i]);
        }

        precondition(p, pHat);
        multiply(pHat, v);
        alpha = rhoNew/dot(n, rHat, v);

        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            s[i] = r[i] - alpha*v[i];
        }

        const scalar sNorm = std::sqrt(dot(n, s, s))/bNorm;
        if (sNorm <= tolerance)
        {
            #pragma omp parallel for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                x[i] += alpha*pHat[i];
            }
            res.residual = sNorm;
            res.converged = true;
            return res;
        }

        precondition(s, sHat);
        multiply(sHat, t);

        scalar tsTt[2];
        fixedOrderSums<2>
        (
            n,
            [t, s](const label i, scalar* a)
            {
                a[0] += t[i]*s[i];
                a[1] += t[i]*t[i];
            },
            tsTt
        );
        omega = (tsTt[1] > 0) ? tsTt[0]/tsTt[1] : 0;

        const scalar rr = fixedOrderSum
        (
            n,
            [=](const label i)
            {
                x[i] += alpha*pHat[i] + omega*sHat[i];
                r[i] = s[i] - omega*t[i];
                return r[i]*r[i];
            }
        );

        res.residual = std::sqrt(rr)/bNorm;
        if (!std::isfinite(res.residual))
        {
            break;
        }
        if (res.residual <= tolerance)
        {
            res.converged = true;
            return res;
        }
        if (omega == 0)
        {
            break;
        }
        rho = rhoNew;
    }

    return res;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
