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
    Foam::isphTurbulenceModels::laminar

Description
    No sub-particle-scale stress: only the laminar viscosity of eq. (10).

SourceFiles
    isphLaminar.C

\*---------------------------------------------------------------------------*/

#ifndef isphTurbulenceModels_laminar_H
#define isphTurbulenceModels_laminar_H

#include "isphTurbulenceModel.H"

namespace Foam
{
namespace isphTurbulenceModels
{

class laminar
:
    public isphTurbulenceModel
{
public:

    TypeName("laminar");

    explicit laminar(const dictionary&)
    {}

    virtual ~laminar() = default;

    virtual bool active() const
    {
        return false;
    }

    virtual void addStressDivergence
    (
        const neighbourList&,
        const mirrorParticles&,
        const wallGeometry&,
        const scalar,
        const scalar,
        const scalar,
        const UList<vector>&,
        const UList<vector>&,
        vectorField&
    )
    {}

    virtual scalar nutMax() const
    {
        return 0;
    }
};

} // End namespace isphTurbulenceModels
} // End namespace Foam

#endif

// ************************************************************************* //
