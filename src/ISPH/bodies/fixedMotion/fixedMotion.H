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
    Foam::bodyMotions::fixed

Description
    A body that does not move (its force is still computed and written).

    \verbatim
    motion
    {
        type        fixed;
    }
    \endverbatim

SourceFiles
    fixedMotion.C

\*---------------------------------------------------------------------------*/

#ifndef bodyMotions_fixed_H
#define bodyMotions_fixed_H

#include "bodyMotion.H"

namespace Foam
{
namespace bodyMotions
{

class fixed
:
    public bodyMotion
{
public:

    TypeName("fixed");

    explicit fixed(const dictionary& dict)
    :
        bodyMotion(dict)
    {}

    virtual bool coupled() const
    {
        return false;
    }

    virtual scalar predictAcceleration(const state&, const scalar, const scalar) const
    {
        return 0;
    }

    virtual void advance
    (
        state& st,
        const scalar,
        const scalar,
        const scalar,
        const vector&,
        const fluidForce&
    ) const
    {
        st.U = 0;
        st.a = 0;
    }
};

} // End namespace bodyMotions
} // End namespace Foam

#endif

// ************************************************************************* //
