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
    Foam::bodyMotions::coupledSlide

Description
    A slide with one degree of freedom along its incline, driven by gravity
    and the fluid force (seed paper eq. 16), with optional Coulomb friction:

        M a = M g.d + F(a).d - mu N sign(U),   N = -(M g + F(a)).n

    d the unit direction down the incline, n the unit normal of the incline
    pointing into the body (n.g < 0), N the support force of the incline.
    F(a) is affine in a (see bodyMotion), so the equation is solved exactly
    for a at the end of the step; the motion is then integrated with the
    trapezoidal rule, U1 = U + a dt, s1 = s + (U + U1) dt/2 (exact for a
    constant acceleration).  Friction cannot reverse the motion: a slide
    that friction brings to rest stays at rest.

    \verbatim
    motion
    {
        type        coupledSlide;
        direction   (1 0 -1);   // down the incline
        friction    0;          // Coulomb coefficient mu (paper: 0)
    }
    \endverbatim

SourceFiles
    coupledSlide.C

\*---------------------------------------------------------------------------*/

#ifndef bodyMotions_coupledSlide_H
#define bodyMotions_coupledSlide_H

#include "bodyMotion.H"

namespace Foam
{
namespace bodyMotions
{

class coupledSlide
:
    public bodyMotion
{
    const scalar mu_;

public:

    TypeName("coupledSlide");

    explicit coupledSlide(const dictionary& dict);

    virtual bool coupled() const
    {
        return true;
    }

    virtual scalar predictAcceleration
    (
        const state& st,
        const scalar,
        const scalar
    ) const
    {
        return st.stopped ? 0 : st.a;
    }

    virtual void advance
    (
        state& st,
        const scalar t,
        const scalar dt,
        const scalar mass,
        const vector& g,
        const fluidForce& F
    ) const;
};

} // End namespace bodyMotions
} // End namespace Foam

#endif

// ************************************************************************* //
