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
    The SPH operators of the seed paper, one function each, evaluated over
    the step's neighbourList (fluid and visible mirror neighbours).  All
    particles share the mass m and density rho (incompressible), V = m/rho.
    Values of neighbour j come from the fluid array when j < nFluid and from
    the mirror array otherwise.

        laplacianU      eq. (10)  (nu0 lap u)_i
        stressDivergence eq. (11) (1/rho div tau)_i
        pressureGradient eq. (12) (1/rho grad p)_i
        divergence      eq. (13)  (div u)_i  (the paper writes -div u)
        laplacianCoeff  eq. (14)  coefficient of p_ij in div(grad p/rho)_i
        numberDensity   eq. (17)
        symmetryMeasure eq. (18), as the norm of the vector sum (notes)
        velocityGradient          (grad u)_i
        strainRate                S_i = symm (grad u)_i, the SPS strain rate

    eta^2 = (0.1 h)^2 in (10) and (14).

SourceFiles
    sphOperators.C

\*---------------------------------------------------------------------------*/

#ifndef sphOperators_H
#define sphOperators_H

#include "neighbourList.H"
#include "tensorField.H"
#include "symmTensorField.H"
#include "planar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace isph
{

//- Value of neighbour j from the fluid or the mirror array
template<class Type>
inline const Type& value
(
    const label j,
    const label nFluid,
    const UList<Type>& fluid,
    const UList<Type>& mirror
)
{
    return (j < nFluid) ? fluid[j] : mirror[j - nFluid];
}


//- Eq. (14): the pair coefficient a_ij such that
//  div(grad p/rho)_i = sum_j a_ij (p_i - p_j); a_ij < 0
inline scalar laplacianCoeff
(
    const scalar mj,
    const scalar rhoi,
    const scalar rhoj,
    const vector& rij,
    const vector& gradW,
    const scalar eta2
)
{
    const scalar rhoSum = rhoi + rhoj;
    return 8*mj/(rhoSum*rhoSum)*(rij & gradW)/(magSqr(rij) + eta2);
}


//- Eq. (17): sum_j W_ij V_j, self included, over the fluid neighbours
//  only (ndFluid: the free-surface test) and over fluid and mirror
//  neighbours (ndAll: the particle density next to walls too)
void numberDensity
(
    const neighbourList& nl,
    const scalar V,
    const scalar W0,
    scalarField& ndFluid,
    scalarField& ndAll
);

//- Eq. (18), vector form: sum_j V_j (r_ij/d0) W_ij (its norm is the
//  symmetry measure; it points out of the fluid at a free surface)
void symmetryVector
(
    const neighbourList& nl,
    const scalar V,
    const scalar d0,
    vectorField& result
);

//- Eq. (18) as printed: sum_j V_j (x_ij + z_ij)/d0 W_ij, absolute value
void symmetryMeasurePrinted
(
    const neighbourList& nl,
    const scalar V,
    const scalar d0,
    scalarField& result
);

//- Eq. (13): div(u)_i = -sum_j V_j (u_i - u_j).grad W_ij
void divergence
(
    const neighbourList& nl,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    scalarField& result
);

//- Eq. (10): (nu lap u)_i = sum_j 4 m (2 mu)/((2 rho)^2 (r^2 + eta^2))
//  (r_ij.grad W_ij) u_ij, added to result
void addLaplacianU
(
    const neighbourList& nl,
    const scalar m,
    const scalar rho,
    const scalar nu,
    const scalar eta2,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    vectorField& result
);

//- Eq. (12) at particle i (see pressureGradient)
inline vector pressureGradientAt
(
    const neighbourList& nl,
    const label i,
    const scalar m,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror
)
{
    const label n = nl.nFluid();
    vector sum(Zero);
    const scalar pi = p[i];
    for (const label pairI : nl.pairs(i))
    {
        const scalar pj = value(nl.j(pairI), n, p, pMirror);
        sum += (pi + pj)*nl.gradW(i, pairI);
    }
    return (m/(rho*rho))*sum;
}

//- The corrected pressure gradient at particle i (see
//  pressureGradientCorrected)
inline vector pressureGradientCorrectedAt
(
    const neighbourList& nl,
    const label i,
    const scalar V,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror
)
{
    const label n = nl.nFluid();
    // 2x2 in x-z
    scalar bxx = 0, bxz = 0, bzx = 0, bzz = 0;
    vector sum(Zero);
    const scalar pi = p[i];
    for (const label pairI : nl.pairs(i))
    {
        const vector& gW = nl.gradW(i, pairI);
        const vector& rij = nl.rij(i, pairI);
        // r_j - r_i = -r_ij
        bxx -= gW.x()*rij.x();
        bxz -= gW.x()*rij.z();
        bzx -= gW.z()*rij.x();
        bzz -= gW.z()*rij.z();
        sum += (value(nl.j(pairI), n, p, pMirror) - pi)*gW;
    }
    bxx *= V; bxz *= V; bzx *= V; bzz *= V;
    sum *= V;

    const scalar det = bxx*bzz - bxz*bzx;
    vector grad(sum);
    if (det > 0.05)
    {
        // sum_a = B_ab G_b with B_ab = sum V gW_a (r_j - r_i)_b
        grad.x() = ( bzz*sum.x() - bxz*sum.z())/det;
        grad.z() = (-bzx*sum.x() + bxx*sum.z())/det;
    }
    makePlanar(grad);
    return grad/rho;
}

//- Eq. (12): (grad p/rho)_i = sum_j m (p_i/rho^2 + p_j/rho^2) grad W_ij
void pressureGradient
(
    const neighbourList& nl,
    const scalar m,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror,
    vectorField& result
);

//- Kernel-gradient-corrected pressure gradient (not in the paper):
//  (grad p/rho)_i = B_i^-1 sum_j V_j (p_j - p_i) grad W_ij / rho with
//  B_i = sum_j V_j grad W_ij (r_j - r_i), exact for linear p also where
//  the support is truncated (free surface); B = I where it is near
//  singular (det B < 0.05, e.g. an isolated particle)
void pressureGradientCorrected
(
    const neighbourList& nl,
    const scalar V,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror,
    vectorField& result
);

//- (grad u)_i = sum_j V_j (u_j - u_i) grad W_ij (outer product grad W u;
//  (grad u)_ab = d u_b / d x_a, OpenFOAM's convention) at particle i
inline tensor velocityGradientAt
(
    const neighbourList& nl,
    const label i,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror
)
{
    const label n = nl.nFluid();
    tensor sum(Zero);
    const vector& Ui = U[i];
    for (const label pairI : nl.pairs(i))
    {
        const vector& Uj = value(nl.j(pairI), n, U, Umirror);
        sum += nl.gradW(i, pairI)*(Uj - Ui);
    }
    return V*sum;
}

//- (grad u)_i of every fluid particle
void velocityGradient
(
    const neighbourList& nl,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    tensorField& result
);

//- S_i = symm (grad u)_i of every fluid particle: the strain rate of the
//  SPS model, without storing the full gradient
void strainRate
(
    const neighbourList& nl,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    symmTensorField& result
);

//- Eq. (11): (div tau/rho)_i = sum_j m (tau_i/rho^2 + tau_j/rho^2).grad W_ij,
//  added to result
void addStressDivergence
(
    const neighbourList& nl,
    const scalar m,
    const scalar rho,
    const UList<symmTensor>& tau,
    const UList<symmTensor>& tauMirror,
    vectorField& result
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace isph
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
