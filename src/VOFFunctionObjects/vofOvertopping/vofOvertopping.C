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

#include "vofOvertopping.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "upwind.H"
#include "processorPolyPatch.H"
#include "MinMax.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(vofOvertopping, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        vofOvertopping,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::vofOvertopping::findCrestFaces()
{
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();

    // A face across x above the crest's foot; owned processor faces too
    auto candidate = [&](const label facei)
    {
        const scalar a = mag(Sf[facei]);
        return a > VSMALL && mag(Sf[facei].x()) > 0.999*a
            && Cf[facei].z() > crest_.z();
    };
    DynamicList<label> faces;
    for (label facei = 0; facei < mesh_.nInternalFaces(); ++facei)
    {
        if (candidate(facei)) faces.append(facei);
    }
    for (const polyPatch& pp : patches)
    {
        const auto* ppp = isA<processorPolyPatch>(pp);
        if (ppp && ppp->owner())
        {
            forAll(pp, i)
            {
                if (candidate(pp.start() + i)) faces.append(pp.start() + i);
            }
        }
    }

    // The plane of such faces nearest the crest line
    scalar dMin = GREAT;
    for (const label facei : faces)
    {
        dMin = min(dMin, mag(Cf[facei].x() - crest_.x()));
    }
    reduce(dMin, minOp<scalar>());
    if (dMin == GREAT)
    {
        FatalErrorInFunction
            << "Function object " << name() << ": no face across x above"
            << " the crest z = " << crest_.z() << exit(FatalError);
    }
    const scalar tol = dMin + 1e-6*mag(mesh_.bounds().span());

    DynamicList<label> chosen;
    DynamicList<scalar> sign;
    scalar xSum = 0;
    for (const label facei : faces)
    {
        if (mag(Cf[facei].x() - crest_.x()) <= tol)
        {
            chosen.append(facei);
            sign.append(Sf[facei].x() > 0 ? 1 : -1);
            xSum += Cf[facei].x();
        }
    }
    label nChosen = chosen.size();
    reduce(nChosen, sumOp<label>());
    reduce(xSum, sumOp<scalar>());
    xPlane_ = xSum/max(nChosen, label(1));

    crestFaces_.transfer(chosen);
    crestSign_.transfer(sign);

    if (mag(xPlane_ - crest_.x()) > 0.5*tol + SMALL)
    {
        Info<< type() << " " << name() << ": the nearest plane of faces to"
            << " the crest line x = " << crest_.x() << " is at x = "
            << xPlane_ << endl;
    }
}


Foam::tmp<Foam::surfaceScalarField>
Foam::functionObjects::vofOvertopping::waterFlux() const
{
    const auto* alphaPhi = findObject<surfaceScalarField>(alphaPhiName_);
    if (alphaPhi)
    {
        return tmp<surfaceScalarField>(*alphaPhi);
    }

    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const surfaceScalarField& phi = lookupObject<surfaceScalarField>(phiName_);
    return phi*upwind<scalar>(mesh_, phi).interpolate(alpha);
}


Foam::scalar Foam::functionObjects::vofOvertopping::waterInDomain() const
{
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    return gSum(alpha.primitiveField()*mesh_.V())/thickness_;
}


void Foam::functionObjects::vofOvertopping::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Overtopping (VOF): water over the crest line");
    writeHeaderValue(os, "crest x", xPlane_);
    writeHeaderValue(os, "crest z", crest_.z());
    writeHeaderValue(os, "width", width_);
    writeHeader
    (
        os,
        "q: discharge per metre since the last write [m2/s]; V: volume per"
        " metre [m2]; VL: over the width [L]"
    );
    writeCommented(os, "Time");
    writeTabbed(os, "q");
    writeTabbed(os, "V");
    writeTabbed(os, "VL");
    os  << endl;

    if (balanceFile_.valid())
    {
        OFstream& b = balanceFile_();
        writeHeader(b, "Water balance (VOF), per metre of width [m2]");
        writeHeader
        (
            b,
            "domain + out (through the boundary since the start) = total;"
            " change: (total - start)/start [%]"
        );
        writeHeaderValue(b, "start", V0_);
        writeCommented(b, "Time");
        writeTabbed(b, "domain");
        writeTabbed(b, "out");
        writeTabbed(b, "total");
        writeTabbed(b, "change");
        b   << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::vofOvertopping::vofOvertopping
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "overtopping", dict),
    crest_(Zero),
    width_(1),
    alphaName_("alpha.water"),
    alphaPhiName_(),
    phiName_("phi"),
    crestFaces_(),
    crestSign_(),
    xPlane_(0),
    thickness_(mesh_.bounds().span().y()),
    V_(0),
    Vout_(0),
    V0_(-1),
    tLast_(runTime.value()),
    VLast_(0),
    writtenHeader_(false),
    balanceFile_()
{
    read(dict);

    // A restart carries on from the state of the last write
    getProperty("V", V_);
    getProperty("Vout", Vout_);
    getProperty("V0", V0_);
    VLast_ = V_;

    if (V0_ < 0 && foundObject<volScalarField>(alphaName_))
    {
        V0_ = waterInDomain();
    }

    if (Pstream::master() && writeToFile())
    {
        balanceFile_ = createFile("waterVolume");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::vofOvertopping::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    crest_ = dict.get<point>("crest");
    width_ = dict.getCheckOrDefault<scalar>
    (
        "width", 1, scalarMinMax(VSMALL, GREAT)
    );
    alphaName_ = dict.getOrDefault<word>("alpha", "alpha.water");
    const word phase = alphaName_.find('.') == std::string::npos
        ? word::null : word(alphaName_.substr(alphaName_.find('.') + 1));
    alphaPhiName_ = dict.getOrDefault<word>
    (
        "alphaPhi", IOobject::groupName("alphaPhi0", phase)
    );
    phiName_ = dict.getOrDefault<word>("phi", "phi");

    if (thickness_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": the mesh has no thickness"
            << " in y (a 2D x-z mesh one cell thick is expected)"
            << exit(FatalIOError);
    }

    const boundBox& bb = mesh_.bounds();
    if (crest_.x() <= bb.min().x() || crest_.x() >= bb.max().x())
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": the crest x = "
            << crest_.x() << " lies outside the mesh (x from "
            << bb.min().x() << " to " << bb.max().x() << ")"
            << exit(FatalIOError);
    }

    findCrestFaces();

    label nFaces = crestFaces_.size();
    reduce(nFaces, sumOp<label>());
    Info<< type() << " " << name() << ": crest line x = " << xPlane_
        << " above z = " << crest_.z() << " (" << nFaces << " faces), width "
        << width_ << ", flux " << alphaPhiName_ << nl << endl;

    return true;
}


bool Foam::functionObjects::vofOvertopping::execute()
{
    if
    (
        !foundObject<volScalarField>(alphaName_)
     || (
            !foundObject<surfaceScalarField>(alphaPhiName_)
         && !foundObject<surfaceScalarField>(phiName_)
        )
    )
    {
        // No flux to integrate (postProcess on a written time, a mesh
        // utility)
        return true;
    }

    if (mesh_.changing())
    {
        findCrestFaces();
    }

    const tmp<surfaceScalarField> tflux = waterFlux();
    const surfaceScalarField& flux = tflux();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();

    scalar over = 0;
    forAll(crestFaces_, i)
    {
        const label facei = crestFaces_[i];
        scalar f;
        if (facei < mesh_.nInternalFaces())
        {
            f = flux[facei];
        }
        else
        {
            const label patchi = patches.whichPatch(facei);
            f = flux.boundaryField()[patchi][facei - patches[patchi].start()];
        }
        over += crestSign_[i]*f;
    }

    scalar out = 0;
    forAll(patches, patchi)
    {
        if (!patches[patchi].coupled())
        {
            out += sum(flux.boundaryField()[patchi]);
        }
    }

    reduce(over, sumOp<scalar>());
    reduce(out, sumOp<scalar>());

    const scalar dt = time_.deltaTValue();
    V_ += dt*over/thickness_;
    Vout_ += dt*out/thickness_;

    if (V0_ < 0)
    {
        // Fields were not there at construction: the start is this step's
        // old time
        const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
        V0_ = gSum(alpha.oldTime().primitiveField()*mesh_.V())/thickness_;
    }

    return true;
}


bool Foam::functionObjects::vofOvertopping::write()
{
    if (!foundObject<volScalarField>(alphaName_))
    {
        return true;    // not a VOF run (a mesh utility)
    }

    const scalar t = time_.value();
    const scalar q = (t > tLast_) ? (V_ - VLast_)/(t - tLast_) : 0;
    tLast_ = t;
    VLast_ = V_;

    const scalar domain = waterInDomain();
    const scalar total = domain + Vout_;
    const scalar change = (V0_ > 0) ? 100*(total - V0_)/V0_ : 0;

    Log << type() << " " << name() << ": V " << V_ << " m2 ("
        << 1000*width_*V_ << " L), q " << q << " m2/s; balance: domain "
        << domain << " + out " << Vout_ << " = " << total << " m2 (start "
        << V0_ << ", change " << change << " %)" << nl << endl;

    if (Pstream::master() && writeToFile())
    {
        if (!writtenHeader_)
        {
            writeFileHeader(file());
            writtenHeader_ = true;
        }

        OFstream& os = file();
        writeCurrentTime(os);
        os  << token::TAB << q << token::TAB << V_
            << token::TAB << 1000*width_*V_ << endl;

        if (balanceFile_.valid())
        {
            OFstream& b = balanceFile_();
            writeCurrentTime(b);
            b   << token::TAB << domain << token::TAB << Vout_
                << token::TAB << total << token::TAB << change << endl;
        }
    }

    setProperty("V", V_);
    setProperty("Vout", Vout_);
    setProperty("V0", V0_);

    return true;
}


// ************************************************************************* //
