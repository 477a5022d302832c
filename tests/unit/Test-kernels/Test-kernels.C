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
    Test-kernels

Description
    Unit test of the SPH kernels (cubicBSpline, WendlandC2) selected by
    SPHKernel::New with h = 1.3 d0:
    - h() = hByD0 d0 and support() = qMax h;
    - the 2D integral of W (composite Gauss-Legendre in r on each
      polynomial piece, times 2 pi r) is 1 to 1e-6, and a Cartesian
      midpoint quadrature (h/400) agrees to 1e-5;
    - dWdr equals a central finite difference of W to 1e-6 relative;
    - W (and dW/dr) are continuous at q = 1 and q = 2, W = 0 beyond;
    - on a square lattice of spacing d0: sum_j W_ij d0^2 = 1 within 1%
      (cubicBSpline) or 1.5% (WendlandC2, whose sum at h = 1.3 d0 is
      1.0105) and equal to an independently computed reference to 1e-10;
      the support holds 21 particles; sum_j d0^2 grad W_ij = 0 and
      -sum_j d0^2 r_ij (x) grad W_ij = I within 3%; at an off-lattice
      point the W sum is within the same tolerance, |sum V grad W| d0 and
      |B - I| are below 0.05;
    - an unknown kernel type and an hByD0 out of range are FatalIOErrors.

    Prints one line "PASS: ..." or "FAIL: ..." per check; exit status 0 when
    all pass, 1 otherwise.

\*---------------------------------------------------------------------------*/

#include <vector>
#include "SPHKernel.H"
#include "IStringStream.H"
#include "tensor.H"
#include "mathematicalConstants.H"
#include "isphTestTools.H"

#include <cmath>
#include <string>

using namespace Foam;
using namespace Foam::isphTest;

// * * * * * * * * * * * * * * * * Quadrature  * * * * * * * * * * * * * * * //

//- int_a^b f(r) dr by composite 5-point Gauss-Legendre on n intervals
template<class F>
static double gauss(F&& f, const double a, const double b, const label n)
{
    static const double x[5] =
    {
        0.0,
        -0.5384693101056831, 0.5384693101056831,
        -0.9061798459386640, 0.9061798459386640
    };
    static const double w[5] =
    {
        0.5688888888888889,
        0.4786286704993665, 0.4786286704993665,
        0.2369268850561891, 0.2369268850561891
    };

    const double dx = (b - a)/n;
    double sum = 0;
    for (label k = 0; k < n; ++k)
    {
        const double mid = a + (k + 0.5)*dx;
        for (int g = 0; g < 5; ++g)
        {
            sum += w[g]*f(mid + 0.5*dx*x[g]);
        }
    }
    return 0.5*dx*sum;
}


// * * * * * * * * * * * * * * * * Lattice sums  * * * * * * * * * * * * * * //

struct latticeSums
{
    double W = 0;        // sum V W (self included)
    vector gradW = Zero; // sum V grad W
    tensor B = Zero;     // -sum V r_ij (x) grad W
    label n = 0;         // neighbours with W > 0 (self included)
};


static latticeSums lattice
(
    const SPHKernel& kernel,
    const scalar d0,
    const vector& ri
)
{
    latticeSums s;
    const scalar V = d0*d0;
    const label nMax = label(kernel.support()/d0) + 3;
    for (label a = -nMax; a <= nMax; ++a)
    {
        for (label b = -nMax; b <= nMax; ++b)
        {
            const vector rj(a*d0, 0, b*d0);
            const vector rij(ri - rj);
            const scalar r = mag(rij);
            const scalar W = kernel.W(r);
            s.W += V*W;
            s.gradW += V*kernel.gradW(rij, r);
            s.B -= V*(rij*kernel.gradW(rij, r));
            if (W > 0) ++s.n;
        }
    }
    return s;
}


// * * * * * * * * * * * * * * * * * One kernel * * * * * * * * * * * * * * * //

static void testKernel
(
    const word& type,
    const scalar latticeTol,
    const scalar latticeRef
)
{
    const scalar d0 = 0.01;
    const scalar hByD0 = 1.3;

    const dictionary dict
    (
        IStringStream("type " + type + "; hByD0 1.3;")()
    );
    autoPtr<SPHKernel> kPtr(SPHKernel::New(dict, d0));
    const SPHKernel& kernel = kPtr();
    const std::string tag(type + ": ");

    const scalar h = kernel.h();
    const scalar rs = kernel.support();

    check
    (
        kernel.type() == type
     && std::abs(h - hByD0*d0) < 1e-15
     && std::abs(kernel.qMax() - 2) < 1e-15
     && std::abs(rs - 2*h) < 1e-15,
        tag + "type " + kernel.type() + ", h = 1.3 d0 (" + num(h)
      + "), support = 2 h (" + num(rs) + ")"
    );

    // evaluate(r) gives W(r) and dWdr(r) to the bit, in, across and
    // beyond the support
    {
        bool same = true;
        for (label k = 0; k <= 2100; ++k)
        {
            const scalar r = 1e-3*k*h;
            scalar w = -1, dw = -1;
            kernel.evaluate(r, w, dw);
            same = same && w == kernel.W(r) && dw == kernel.dWdr(r);
        }
        check(same, tag + "evaluate = (W, dWdr) to the bit at 2,101 radii");
    }

    // evaluateSquared (the neighbour list's batch, packed where it can be)
    // gives evaluate's W and dWdr/r to the bit, 0 at r = 0; an odd count
    // and r2 read in place of dWdrByR, as the neighbour list calls it
    {
        const label n = 2101;
        std::vector<scalar> r2(n), W(n), D(n);
        for (label k = 0; k < n; ++k)
        {
            // radii in, across (q = 1, 2 exactly) and beyond the support
            r2[k] = sqr((k % 7 == 3) ? (k % 2 ? h : 2*h) : 1e-3*k*h);
            D[k] = r2[k];
        }
        kernel.evaluateSquared(n, D.data(), W.data(), D.data());
        bool same = true;
        for (label k = 0; k < n; ++k)
        {
            const scalar r = std::sqrt(r2[k]);
            scalar w = -1, dw = -1;
            kernel.evaluate(r, w, dw);
            const scalar byR = (r > VSMALL) ? dw/r : 0;
            same = same && W[k] == w && D[k] == byR;
        }
        check
        (
            same,
            tag + "evaluateSquared = (W, dWdr/r) to the bit at 2,101 radii"
        );
    }

    // 2D integral, polar: int 2 pi r W dr over [0, h] and [h, 2h]
    const double pi = constant::mathematical::pi;
    auto f = [&](const double r){ return 2*pi*r*kernel.W(r); };
    const double Ipolar = gauss(f, 0, h, 200) + gauss(f, h, 2*h, 200);
    check
    (
        std::abs(Ipolar - 1) < 1e-6,
        tag + "polar integral of W = 1 to 1e-6: " + num(Ipolar)
      + " (error " + num(Ipolar - 1) + ")"
    );

    // Radial integral beyond the support vanishes (W = 0 for q >= 2)
    const double Iout = gauss(f, 2*h, 3*h, 50);
    check
    (
        Iout == 0,
        tag + "integral of W over 2h < r < 3h is 0: " + num(Iout)
    );

    // Cartesian midpoint quadrature on a fine grid (N per h)
    {
        const label N = 400;
        const double dx = h/N;
        const label nMax = 2*N + 1;
        double I = 0;
        for (label a = -nMax; a < nMax; ++a)
        {
            for (label b = -nMax; b < nMax; ++b)
            {
                const double x = (a + 0.5)*dx, z = (b + 0.5)*dx;
                I += kernel.W(std::sqrt(x*x + z*z));
            }
        }
        I *= dx*dx;
        check
        (
            std::abs(I - 1) < 1e-5,
            tag + "Cartesian midpoint integral of W (h/400) = 1 to 1e-5: "
          + num(I) + " (error " + num(I - 1) + ")"
        );
    }

    // dW/dr against a central difference of W
    {
        double worst = 0;
        double worstQ = 0;
        const double eps = 1e-5*h;
        for (label k = 1; k < 200; ++k)
        {
            const double q = 0.01*k;
            if (std::abs(q - 1) < 0.005 || q > 1.99) continue;
            const double r = q*h;
            const double fd =
                (kernel.W(r + eps) - kernel.W(r - eps))/(2*eps);
            const double rel =
                std::abs(kernel.dWdr(r) - fd)/std::abs(kernel.dWdr(r));
            if (!(rel <= worst))
            {
                worst = rel;
                worstQ = q;
            }
        }
        check
        (
            worst < 1e-6,
            tag + "dWdr = central difference of W (q = 0.01..1.98) to 1e-6"
            " relative: worst " + num(worst) + " at q = " + num(worstQ)
        );

        check
        (
            kernel.dWdr(0.5*h) < 0 && kernel.dWdr(1.5*h) < 0
         && kernel.dWdr(0) == 0 && kernel.dWdr(2*h) == 0
         && kernel.dWdr(2.5*h) == 0,
            tag + "dWdr < 0 inside, dWdr(0) = 0, dWdr = 0 for q >= 2"
        );
    }

    // Continuity at q = 1 and q = 2
    {
        const double W0 = kernel.W(0);
        const double d = 1e-10;
        const double jump1 =
            std::abs(kernel.W(h*(1 + d)) - kernel.W(h*(1 - d)))/W0;
        const double djump1 =
            std::abs(kernel.dWdr(h*(1 + d)) - kernel.dWdr(h*(1 - d)))
           /std::abs(kernel.dWdr(h));
        const double atTwo = std::abs(kernel.W(h*(2 - d)))/W0;
        check
        (
            jump1 < 1e-8 && djump1 < 1e-8,
            tag + "W and dWdr continuous at q = 1: jumps " + num(jump1)
          + ", " + num(djump1)
        );
        check
        (
            atTwo < 1e-12 && kernel.W(2*h) == 0 && kernel.W(2.0001*h) == 0
         && kernel.W(10*h) == 0,
            tag + "W continuous at q = 2 (W(2h-) / W(0) = " + num(atTwo)
          + "), W = 0 for q >= 2"
        );
        check
        (
            W0 > 0 && kernel.W(0.5*h) < W0 && kernel.W(1.5*h) > 0,
            tag + "W(0) = " + num(W0) + " > 0, decreasing, positive inside"
        );
    }

    // Lattice sums at a lattice point
    {
        const latticeSums s(lattice(kernel, d0, Zero));
        check
        (
            std::abs(s.W - 1) < latticeTol,
            tag + "lattice sum of W d0^2 = 1 within " + num(100*latticeTol)
          + "%: " + num(s.W)
          + " (" + std::to_string(s.n) + " particles in the support)"
        );
        check
        (
            std::abs(s.W - latticeRef) < 1e-10,
            tag + "lattice sum of W d0^2 = independent reference "
          + num(latticeRef) + " to 1e-10"
        );
        check
        (
            s.n == 21,
            tag + "support 2.6 d0 holds 21 lattice particles: "
          + std::to_string(s.n)
        );
        check
        (
            mag(s.gradW)*d0 < 1e-12,
            tag + "lattice sum of d0^2 grad W = 0: |sum| d0 = "
          + num(mag(s.gradW)*d0)
        );
        const double err =
            max
            (
                max(std::abs(s.B.xx() - 1), std::abs(s.B.zz() - 1)),
                max(std::abs(s.B.xz()), std::abs(s.B.zx()))
            );
        check
        (
            err < 0.03
         && s.B.xy() == 0 && s.B.yx() == 0 && s.B.yz() == 0 && s.B.zy() == 0,
            tag + "-sum d0^2 r_ij (x) grad W = I (x-z) within 3%: xx "
          + num(s.B.xx()) + " zz " + num(s.B.zz()) + " xz " + num(s.B.xz())
        );
    }

    // Lattice sums at an off-lattice point (a shifted lattice)
    {
        const latticeSums s
        (
            lattice(kernel, d0, vector(0.3*d0, 0, 0.17*d0))
        );
        const double err =
            max
            (
                max(std::abs(s.B.xx() - 1), std::abs(s.B.zz() - 1)),
                max(std::abs(s.B.xz()), std::abs(s.B.zx()))
            );
        check
        (
            std::abs(s.W - 1) < latticeTol && mag(s.gradW)*d0 < 0.05
         && err < 0.05,
            tag + "off-lattice point (0.3, 0.17) d0: sum W V = " + num(s.W)
          + ", |sum V grad W| d0 = " + num(mag(s.gradW)*d0)
          + ", max |B - I| = " + num(err)
        );
    }
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    // Lattice sums of W d0^2 at h = 1.3 d0, computed independently (Python,
    // double precision, same formulas): the Wendland kernel's discrete
    // sum is 1.0105 at h/d0 = 1.3 (it needs h/d0 ~ 2 to get within 0.2%),
    // so its tolerance is 1.5% instead of 1%
    testKernel("cubicBSpline", 0.01, 0.9999467689558732);
    testKernel("WendlandC2", 0.015, 1.010473152107087);

    // Default type is cubicBSpline, default hByD0 1.3
    {
        const dictionary dict(IStringStream("")());
        autoPtr<SPHKernel> k(SPHKernel::New(dict, 0.02));
        check
        (
            k->type() == "cubicBSpline" && std::abs(k->h() - 0.026) < 1e-15,
            "empty dictionary: cubicBSpline with h = 1.3 d0 ("
          + k->type() + ", h = " + num(k->h()) + ")"
        );
    }

    // Unknown kernel type, hByD0 outside [1, 3]
    auto selectionFails = [](const std::string& spec)
    {
        return throwsFatal<Foam::IOerror>
        (
            [&spec]()
            {
                IStringStream is(spec);
                const dictionary dict(is);
                autoPtr<SPHKernel> k(SPHKernel::New(dict, 0.01));
            }
        );
    };
    check
    (
        selectionFails("type quinticNonsense; hByD0 1.3;"),
        "unknown kernel type: FatalIOError"
    );
    check
    (
        selectionFails("type WendlandC2; hByD0 5;"),
        "hByD0 5 (outside [1, 3]): FatalIOError"
    );

    return summary();
}


// ************************************************************************* //
