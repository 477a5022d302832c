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
Class
    Foam::SPHKernels::cubicBSpline

Description
    Cubic B-spline kernel of Monaghan & Pongracic (1985), seed paper eq. (15),
    2D normalisation 15/(7 pi h^2), q = r/h:

        W = 15/(7 pi h^2) (2/3 - q^2 + q^3/2)   0 <= q < 1
        W = 15/(7 pi h^2) (2 - q)^3/6           1 <= q < 2
        W = 0                                   q >= 2

    Two misprints of the extracted paper are corrected: the second branch is
    printed (2 - q^3)^3/6 (reading notes), and the cubic term of the first
    branch is printed q^3/3; only q^3/2 makes W continuous at q = 1 and
    normalised to 1 in 2D with 15/(7 pi h^2) (tests/unit/Test-kernels).

SourceFiles
    cubicBSpline.C

\*---------------------------------------------------------------------------*/

#ifndef SPHKernels_cubicBSpline_H
#define SPHKernels_cubicBSpline_H

#include "SPHKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPHKernels
{

/*---------------------------------------------------------------------------*\
                        Class cubicBSpline Declaration
\*---------------------------------------------------------------------------*/

class cubicBSpline
:
    public SPHKernel
{
    // Private Data

        //- 15/(7 pi h^2)
        const scalar sigma_;


public:

    //- Runtime type information
    TypeName("cubicBSpline");


    // Constructors

        //- Construct from coefficients and smoothing length
        cubicBSpline(const dictionary& dict, const scalar h);


    //- Destructor
    virtual ~cubicBSpline() = default;


    // Member Functions

        virtual scalar qMax() const
        {
            return 2;
        }

        virtual scalar W(const scalar r) const;

        virtual scalar dWdr(const scalar r) const;

        virtual void evaluate(const scalar r, scalar& w, scalar& dw) const;

        virtual void evaluateSquared
        (
            const label n,
            const scalar* r2,
            scalar* W,
            scalar* dWdrByR
        ) const;


private:

        //- W and dW/dr of eq. (15), q = r/h: W, dWdr and evaluate (and
        //  through it the pairs evaluateSquared does not pack) take them
        //  from here
        inline void values(const scalar r, scalar& w, scalar& dw) const
        {
            const scalar q = r/h_;
            if (q < 1)
            {
                w = sigma_*(2.0/3.0 - q*q + 0.5*q*q*q);
                dw = sigma_*(-2*q + 1.5*q*q)/h_;
            }
            else if (q < 2)
            {
                const scalar s = 2 - q;
                w = sigma_*s*s*s/6.0;
                dw = -sigma_*0.5*s*s/h_;
            }
            else
            {
                w = 0;
                dw = 0;
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPHKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
