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

#include "sphOperators.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::isph::numberDensity
(
    const neighbourList& nl,
    const scalar V,
    const scalar W0,
    scalarField& ndFluid,
    scalarField& ndAll
)
{
    const label n = nl.nFluid();
    ndFluid.setSize(n);
    ndAll.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sumFluid = W0;
        scalar sumMirror = 0;
        for (const label pairI : nl.pairs(i))
        {
            if (nl.isMirror(nl.j(pairI)))
            {
                sumMirror += nl.W(pairI);
            }
            else
            {
                sumFluid += nl.W(pairI);
            }
        }
        ndFluid[i] = sumFluid*V;
        ndAll[i] = (sumFluid + sumMirror)*V;
    }
}


void Foam::isph::symmetryVector
(
    const neighbourList& nl,
    const scalar V,
    const scalar d0,
    vectorField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        vector sum(Zero);
        for (const label pairI : nl.pairs(i))
        {
            sum += nl.W(pairI)*nl.rij(i, pairI);
        }
        result[i] = (V/d0)*sum;
    }
}


void Foam::isph::symmetryMeasurePrinted
(
    const neighbourList& nl,
    const scalar V,
    const scalar d0,
    scalarField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        for (const label pairI : nl.pairs(i))
        {
            const vector& rij = nl.rij(i, pairI);
            sum += nl.W(pairI)*(rij.x() + rij.z());
        }
        result[i] = mag(sum)*V/d0;
    }
}


void Foam::isph::divergence
(
    const neighbourList& nl,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    scalarField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        const vector& Ui = U[i];
        for (const label pairI : nl.pairs(i))
        {
            const vector& Uj = value(nl.j(pairI), n, U, Umirror);
            sum += ((Ui - Uj) & nl.gradW(i, pairI));
        }
        result[i] = -V*sum;
    }
}


void Foam::isph::addLaplacianU
(
    const neighbourList& nl,
    const scalar m,
    const scalar rho,
    const scalar nu,
    const scalar eta2,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    vectorField& result
)
{
    const label n = nl.nFluid();
    const scalar mu = rho*nu;
    const scalar coeff = 4*m*(2*mu)/sqr(2*rho);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        vector sum(Zero);
        const vector& Ui = U[i];
        for (const label pairI : nl.pairs(i))
        {
            const vector& rij = nl.rij(i, pairI);
            const vector& Uj = value(nl.j(pairI), n, U, Umirror);
            sum +=
                ((rij & nl.gradW(i, pairI))/(magSqr(rij) + eta2))*(Ui - Uj);
        }
        result[i] += coeff*sum;
    }
}


void Foam::isph::pressureGradient
(
    const neighbourList& nl,
    const scalar m,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror,
    vectorField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        result[i] = pressureGradientAt(nl, i, m, rho, p, pMirror);
    }
}


void Foam::isph::pressureGradientCorrected
(
    const neighbourList& nl,
    const scalar V,
    const scalar rho,
    const UList<scalar>& p,
    const UList<scalar>& pMirror,
    vectorField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        result[i] = pressureGradientCorrectedAt(nl, i, V, rho, p, pMirror);
    }
}


void Foam::isph::velocityGradient
(
    const neighbourList& nl,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    tensorField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        result[i] = velocityGradientAt(nl, i, V, U, Umirror);
    }
}


void Foam::isph::strainRate
(
    const neighbourList& nl,
    const scalar V,
    const UList<vector>& U,
    const UList<vector>& Umirror,
    symmTensorField& result
)
{
    const label n = nl.nFluid();
    result.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        result[i] = symm(velocityGradientAt(nl, i, V, U, Umirror));
    }
}


void Foam::isph::addStressDivergence
(
    const neighbourList& nl,
    const scalar m,
    const scalar rho,
    const UList<symmTensor>& tau,
    const UList<symmTensor>& tauMirror,
    vectorField& result
)
{
    const label n = nl.nFluid();
    const scalar coeff = m/(rho*rho);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        vector sum(Zero);
        const symmTensor& taui = tau[i];
        for (const label pairI : nl.pairs(i))
        {
            const symmTensor& tauj = value(nl.j(pairI), n, tau, tauMirror);
            sum += ((taui + tauj) & nl.gradW(i, pairI));
        }
        result[i] += coeff*sum;
    }
}


// ************************************************************************* //
