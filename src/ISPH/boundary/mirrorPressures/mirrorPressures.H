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
Namespace
    Foam::isph

Description
    The pressures of the mirror particles for given fluid pressures: a
    mirror is not an unknown of the PPE, its pressure is its source's plus
    the Neumann offset rho (g - a_wall).(r_mirror - r_source)
    (mirrorParticles::p).  Used by the corrector's pressure gradient and by
    the fluid force on the bodies.

\*---------------------------------------------------------------------------*/

#ifndef mirrorPressures_H
#define mirrorPressures_H

#include "mirrorParticles.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace isph
{

//- pMirror[m] = p of mirror m for the fluid pressures p (resized)
inline void mirrorPressures
(
    const mirrorParticles& mirrors,
    const UList<scalar>& p,
    DynamicField<scalar>& pMirror
)
{
    const label nMirror = mirrors.size();
    pMirror.setSize(nMirror);

    #pragma omp parallel for schedule(static)
    for (label mi = 0; mi < nMirror; ++mi)
    {
        pMirror[mi] = mirrors.p(mi, p);
    }
}

} // End namespace isph
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
