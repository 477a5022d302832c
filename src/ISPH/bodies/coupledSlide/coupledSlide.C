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

#include "coupledSlide.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"

namespace Foam
{
namespace bodyMotions
{
    defineTypeNameAndDebug(coupledSlide, 0);
    addToRunTimeSelectionTable(bodyMotion, coupledSlide, dictionary);
}
}


Foam::bodyMotions::coupledSlide::coupledSlide(const dictionary& dict)
:
    bodyMotion(dict),
    mu_(dict.getCheckOrDefault<scalar>("friction", 0, scalarMinMax::ge(0)))
{}


void Foam::bodyMotions::coupledSlide::advance
(
    state& st,
    const scalar,
    const scalar dt,
    const scalar M,
    const vector& g,
    const fluidForce& F
) const
{
    if (st.stopped)
    {
        st.U = 0;
        st.a = 0;
        return;
    }

    const vector& d = direction_;

    // Normal of the incline into the body: perpendicular to d, against g
    vector n(-d.z(), 0, d.x());
    if ((n & g) > 0)
    {
        n = -n;
    }

    const scalar F0d = (F.F0 & d);
    const scalar Kd = (F.K & d);
    const scalar N0 = -((M*g + F.F0) & n);
    const scalar Kn = (F.K & n);

    // Without friction, or with friction opposing a downward slide
    scalar a =
        (M*(g & d) + F0d - Kd*F.a0)/(M - Kd);

    if (mu_ > 0)
    {
        // N(a) = N0 - Kn (a - a0) >= 0 assumed (the slide rests on the
        // incline); friction mu N opposes the motion down the incline
        const scalar aFric =
            (M*(g & d) + F0d - Kd*F.a0 - mu_*(N0 + Kn*F.a0))
           /(M - Kd - mu_*Kn);

        const scalar N = N0 - Kn*(aFric - F.a0);
        a = (N > 0) ? aFric : a;

        // At rest, or brought to rest: friction holds it
        if (st.U + a*dt < 0)
        {
            a = -st.U/dt;
        }
    }

    const scalar U1 = st.U + a*dt;
    st.s += 0.5*(st.U + U1)*dt;
    st.U = U1;
    st.a = a;
}


// ************************************************************************* //
