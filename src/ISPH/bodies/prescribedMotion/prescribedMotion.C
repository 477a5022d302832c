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

#include "prescribedMotion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace bodyMotions
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(bodyMotion, prescribed, dictionary);
}
}


Foam::bodyMotions::prescribed::prescribed(const dictionary& dict)
:
    bodyMotion(dict),
    displacement_(Function1<scalar>::New("displacement", dict))
{}


Foam::scalar Foam::bodyMotions::prescribed::predictAcceleration
(
    const state& st,
    const scalar t,
    const scalar dt
) const
{
    // Velocity at the end of the step by a central difference
    const scalar t1 = t + dt;
    const scalar h = 0.5*dt;
    const scalar U1 =
        (displacement_->value(t1 + h) - displacement_->value(t1 - h))/(2*h);
    return (U1 - st.U)/dt;
}


void Foam::bodyMotions::prescribed::advance
(
    state& st,
    const scalar t,
    const scalar dt,
    const scalar,
    const vector&,
    const fluidForce&
) const
{
    st.a = predictAcceleration(st, t, dt);
    st.U += st.a*dt;
    st.s = displacement_->value(t + dt);
}

// ************************************************************************* //
