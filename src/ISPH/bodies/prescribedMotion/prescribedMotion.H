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
    Foam::bodyMotions::prescribed

Description
    Displacement along the direction given as an OpenFOAM Function1 of time
    (a table of a measured motion, a polynomial, ...):

    \verbatim
    motion
    {
        type            prescribed;
        direction       (1 0 -1);
        displacement    table ((0 0) (0.5 0.3) (1 0.69));
    }
    \endverbatim

    The displacement is taken exactly at the end of each step; the velocity
    is its central difference there, the acceleration the change of
    velocity over the step.

SourceFiles
    prescribedMotion.C

\*---------------------------------------------------------------------------*/

#ifndef bodyMotions_prescribed_H
#define bodyMotions_prescribed_H

#include "bodyMotion.H"
#include "Function1.H"

namespace Foam
{
namespace bodyMotions
{

class prescribed
:
    public bodyMotion
{
    autoPtr<Function1<scalar>> displacement_;

public:

    TypeName("prescribed");

    explicit prescribed(const dictionary& dict);

    virtual bool coupled() const
    {
        return false;
    }

    virtual scalar predictAcceleration
    (
        const state& st,
        const scalar t,
        const scalar dt
    ) const;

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
