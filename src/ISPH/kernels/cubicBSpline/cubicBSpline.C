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

#include "cubicBSpline.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPHKernels
{
    defineTypeNameAndDebug(cubicBSpline, 0);
    addToRunTimeSelectionTable(SPHKernel, cubicBSpline, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPHKernels::cubicBSpline::cubicBSpline
(
    const dictionary& dict,
    const scalar h
)
:
    SPHKernel(dict, h),
    sigma_(15.0/(7.0*constant::mathematical::pi*h*h))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPHKernels::cubicBSpline::W(const scalar r) const
{
    scalar w, dw;
    values(r, w, dw);
    return w;
}


Foam::scalar Foam::SPHKernels::cubicBSpline::dWdr(const scalar r) const
{
    scalar w, dw;
    values(r, w, dw);
    return dw;
}


void Foam::SPHKernels::cubicBSpline::evaluate
(
    const scalar r,
    scalar& w,
    scalar& dw
) const
{
    values(r, w, dw);
}


void Foam::SPHKernels::cubicBSpline::evaluateSquared
(
    const label n,
    const scalar* r2,
    scalar* W,
    scalar* dWdrByR
) const
{
    label k = 0;

#ifdef __SSE2__
    // Two pairs an instruction: the operations of values(), in its order,
    // for both branches, the branch picked by masks; IEEE arithmetic on
    // packed doubles gives the bits of the scalar code
    const __m128d h = _mm_set1_pd(h_);
    const __m128d sigma = _mm_set1_pd(sigma_);
    const __m128d minusSigmaHalf = _mm_set1_pd(-sigma_*0.5);
    const __m128d one = _mm_set1_pd(1.0);
    const __m128d two = _mm_set1_pd(2.0);
    const __m128d twoThirds = _mm_set1_pd(2.0/3.0);
    const __m128d half = _mm_set1_pd(0.5);
    const __m128d minusTwo = _mm_set1_pd(-2.0);
    const __m128d oneHalf = _mm_set1_pd(1.5);
    const __m128d six = _mm_set1_pd(6.0);
    const __m128d vsmall = _mm_set1_pd(VSMALL);
    auto select = [](const __m128d mask, const __m128d a, const __m128d b)
    {
        return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
    };
    for (; k + 1 < n; k += 2)
    {
        const __m128d r = _mm_sqrt_pd(_mm_loadu_pd(r2 + k));
        const __m128d q = _mm_div_pd(r, h);
        const __m128d qq = _mm_mul_pd(q, q);
        const __m128d s = _mm_sub_pd(two, q);
        // sigma (2/3 - q q + 0.5 q q q), sigma s s s/6
        const __m128d wIn = _mm_mul_pd
        (
            sigma,
            _mm_add_pd
            (
                _mm_sub_pd(twoThirds, qq),
                _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(half, q), q), q)
            )
        );
        const __m128d wOut = _mm_div_pd
        (
            _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(sigma, s), s), s),
            six
        );
        // sigma (-2 q + 1.5 q q), -sigma 0.5 s s (before the /h)
        const __m128d dIn = _mm_mul_pd
        (
            sigma,
            _mm_add_pd
            (
                _mm_mul_pd(minusTwo, q),
                _mm_mul_pd(_mm_mul_pd(oneHalf, q), q)
            )
        );
        const __m128d dOut = _mm_mul_pd(_mm_mul_pd(minusSigmaHalf, s), s);
        const __m128d in = _mm_cmplt_pd(q, one);
        const __m128d mid = _mm_cmplt_pd(q, two);
        const __m128d zero = _mm_setzero_pd();
        _mm_storeu_pd
        (
            W + k, select(in, wIn, select(mid, wOut, zero))
        );
        const __m128d dw =
            _mm_div_pd(select(in, dIn, select(mid, dOut, zero)), h);
        const __m128d pos = _mm_cmpgt_pd(r, vsmall);
        _mm_storeu_pd
        (
            dWdrByR + k,
            _mm_and_pd(pos, _mm_div_pd(dw, select(pos, r, one)))
        );
    }
#endif

    // The rest (all of it without SSE2) pair by pair
    SPHKernel::evaluateSquared(n - k, r2 + k, W + k, dWdrByR + k);
}


// ************************************************************************* //
