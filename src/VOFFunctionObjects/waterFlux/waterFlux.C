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

#include "waterFlux.H"
#include "volFields.H"
#include "upwind.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::waterFlux::waterFlux(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.water")),
    alphaPhiName_(),
    phiName_(dict.getOrDefault<word>("phi", "phi"))
{
    const auto dot = alphaName_.find('.');
    const word phase =
        (dot == std::string::npos) ? word::null : word(alphaName_.substr(dot + 1));
    alphaPhiName_ = dict.getOrDefault<word>
    (
        "alphaPhi", IOobject::groupName("alphaPhi0", phase)
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::waterFlux::hasAlpha() const
{
    return mesh_.foundObject<volScalarField>(alphaName_);
}


bool Foam::waterFlux::hasFlux() const
{
    return hasAlpha()
     && (
            mesh_.foundObject<surfaceScalarField>(alphaPhiName_)
         || mesh_.foundObject<surfaceScalarField>(phiName_)
        );
}


Foam::tmp<Foam::surfaceScalarField> Foam::waterFlux::flux() const
{
    const auto* alphaPhi =
        mesh_.findObject<surfaceScalarField>(alphaPhiName_);
    if (alphaPhi)
    {
        return tmp<surfaceScalarField>(*alphaPhi);
    }

    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);
    const surfaceScalarField& phi =
        mesh_.lookupObject<surfaceScalarField>(phiName_);
    return phi*upwind<scalar>(mesh_, phi).interpolate(alpha);
}


Foam::scalar Foam::waterFlux::inDomain() const
{
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);
    return gSum(alpha.primitiveField()*mesh_.V());
}


Foam::scalar Foam::waterFlux::thickness
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const scalar b = mesh.bounds().span().y();
    if (b <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "The mesh has no thickness in y (a 2D x-z mesh one cell thick"
            << " is expected)" << exit(FatalIOError);
    }
    return b;
}


// ************************************************************************* //
