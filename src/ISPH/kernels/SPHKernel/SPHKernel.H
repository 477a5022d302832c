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
License
    GNU General Public License v3 or later (links OpenFOAM, GPL-3.0+).

Class
    Foam::SPHKernel

Description
    Abstract 2D smoothing kernel W(r, h), selected at run time from
    system/isphSchemes:

    \verbatim
    kernel
    {
        type    cubicBSpline;   // default; seed paper eq. (15)
                                // cubicBSpline | WendlandC2
        hByD0   1.3;            // h/d0, default 1.3, in [1, 3]
    }
    \endverbatim

    A kernel knows its smoothing length h and its support radius (a multiple
    of h).  Evaluation is inline-free on purpose: the neighbour list caches W
    and grad W once per step, so kernels are evaluated once per pair, by
    chunks of pairs (evaluateSquared: one virtual call a chunk, the loop
    inside the kernel, where it can be packed).

SourceFiles
    SPHKernel.C
    SPHKernelNew.C

\*---------------------------------------------------------------------------*/

#ifndef SPHKernel_H
#define SPHKernel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class SPHKernel Declaration
\*---------------------------------------------------------------------------*/

class SPHKernel
{
protected:

    // Protected Data

        //- Smoothing length h
        const scalar h_;


public:

    //- Runtime type information
    TypeName("SPHKernel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            SPHKernel,
            dictionary,
            (const dictionary& dict, const scalar h),
            (dict, h)
        );


    // Constructors

        //- Construct from coefficients and smoothing length
        SPHKernel(const dictionary& dict, const scalar h);

        //- No copy construct
        SPHKernel(const SPHKernel&) = delete;

        //- No copy assignment
        void operator=(const SPHKernel&) = delete;


    // Selectors

        //- Select from the kernel dictionary (entry "type") for spacing d0.
        //  h = hByD0*d0 with hByD0 read from the same dictionary.
        static autoPtr<SPHKernel> New(const dictionary& dict, const scalar d0);


    //- Destructor
    virtual ~SPHKernel() = default;


    // Member Functions

        //- Smoothing length
        scalar h() const
        {
            return h_;
        }

        //- Support radius in units of h (q beyond which W = 0)
        virtual scalar qMax() const = 0;

        //- Support radius
        scalar support() const
        {
            return qMax()*h_;
        }

        //- Kernel value W(r)
        virtual scalar W(const scalar r) const = 0;

        //- Radial derivative dW/dr (negative inside the support)
        virtual scalar dWdr(const scalar r) const = 0;

        //- W(r) and dW/dr(r) in one call (the neighbour search evaluates
        //  both for every pair); the same values as W and dWdr
        virtual void evaluate(const scalar r, scalar& w, scalar& dw) const
        {
            w = W(r);
            dw = dWdr(r);
        }

        //- W and dW/dr/r of n distances given by their squares r2:
        //  W[k] = W(r), dWdrByR[k] = dWdr(r)/r (0 at r = 0), r = sqrt(r2[k]),
        //  the values of evaluate to the bit.  dWdrByR may be r2 (each r2[k]
        //  is read before W[k] and dWdrByR[k] are written).
        virtual void evaluateSquared
        (
            const label n,
            const scalar* r2,
            scalar* W,
            scalar* dWdrByR
        ) const;

        //- Gradient with respect to r_i of W(|r_ij|), r_ij = r_i - r_j
        vector gradW(const vector& rij, const scalar r) const
        {
            return (r > VSMALL) ? (dWdr(r)/r)*rij : Zero;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
