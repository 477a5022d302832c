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

#include "SPSSmagorinsky.H"
#include "sphOperators.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"

namespace Foam
{
namespace isphTurbulenceModels
{
    defineTypeNameAndDebug(SPSSmagorinsky, 0);
    addToRunTimeSelectionTable(isphTurbulenceModel, SPSSmagorinsky, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::isphTurbulenceModels::SPSSmagorinsky::SPSSmagorinsky
(
    const dictionary& dict
)
:
    Cs_(dict.getCheckOrDefault<scalar>("Cs", 0.1, scalarMinMax::ge(0))),
    CI_(dict.getCheckOrDefault<scalar>("CI", 0.00066, scalarMinMax::ge(0))),
    nutMax_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::isphTurbulenceModels::SPSSmagorinsky::addStressDivergence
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
)
{
    const label n = nl.nFluid();
    // tau_ holds the strain rate S first, then the stress made from it
    isph::strainRate(nl, m/rho, U, Umirror, tau_);

    const scalar l2 = sqr(Cs_*d0);
    const scalar kCoeff = CI_*d0*d0;
    scalar nutMax = 0;

    // Eqs. (3), (4)
    #pragma omp parallel for schedule(static) reduction(max:nutMax)
    for (label i = 0; i < n; ++i)
    {
        const symmTensor S(tau_[i]);
        const scalar magS = std::sqrt(2*(S && S));
        const scalar nut = l2*magS;
        const scalar k = kCoeff*magS*magS;
        tau_[i] = rho*(2*nut*S - (2.0/3.0)*k*symmTensor::I);
        nutMax = std::max(nutMax, nut);
    }
    nutMax_ = nutMax;

    const label nMirror = mirrors.size();
    tauMirror_.setSize(nMirror);

    #pragma omp parallel for schedule(static)
    for (label mi = 0; mi < nMirror; ++mi)
    {
        tauMirror_[mi] = mirrors.reflect(walls, mi, tau_[mirrors.source()[mi]]);
    }

    // Eq. (11)
    isph::addStressDivergence(nl, m, rho, tau_, tauMirror_, acc);
}


// ************************************************************************* //
