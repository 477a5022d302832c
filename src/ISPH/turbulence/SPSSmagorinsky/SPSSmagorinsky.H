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
    Foam::isphTurbulenceModels::SPSSmagorinsky

Description
    Sub-particle-scale stress with the modified Smagorinsky model, seed
    paper eqs. (3), (4) and (11) (Lo & Shao 2002):

        tau = rho (2 nu_t S - 2/3 k I),   nu_t = (Cs d0)^2 |S|,
        |S| = sqrt(2 S:S),                 k = CI d0^2 |S|^2,

    S from the SPH velocity gradient; (1/rho) div tau by eq. (11).  Mirror
    particles carry the reflected stress of their source particle
    (mirrorParticles::reflect; at a corner the stress itself).

    \verbatim
    turbulence                  // in constant/isphProperties
    {
        model       SPS;
        Cs          0.1;        // default 0.1, >= 0
        CI          0.00066;    // default 0.00066, >= 0
    }
    \endverbatim

    Limits: the filter width is the particle spacing d0; no wall damping.

SourceFiles
    SPSSmagorinsky.C

\*---------------------------------------------------------------------------*/

#ifndef isphTurbulenceModels_SPSSmagorinsky_H
#define isphTurbulenceModels_SPSSmagorinsky_H

#include "isphTurbulenceModel.H"
#include "symmTensorField.H"

namespace Foam
{
namespace isphTurbulenceModels
{

class SPSSmagorinsky
:
    public isphTurbulenceModel
{
    // Private Data

        const scalar Cs_;
        const scalar CI_;
        scalar nutMax_;

        // Scratch
        //- The strain rate, then the stress (eqs. 3, 4)
        symmTensorField tau_;
        symmTensorField tauMirror_;


public:

    TypeName("SPS");

    explicit SPSSmagorinsky(const dictionary& dict);

    virtual ~SPSSmagorinsky() = default;

    virtual bool active() const
    {
        return true;
    }

    virtual void addStressDivergence
    (
        const neighbourList& nl,
        const mirrorParticles& mirrors,
        const wallGeometry& walls,
        const scalar m,
        const scalar rho,
        const scalar d0,
        const UList<vector>& U,
        const UList<vector>& Umirror,
        vectorField& acc
    );

    virtual scalar nutMax() const
    {
        return nutMax_;
    }
};

} // End namespace isphTurbulenceModels
} // End namespace Foam

#endif

// ************************************************************************* //
