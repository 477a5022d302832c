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
    water_(mesh_, dict),
    crestFaces_(),
    crestSign_(),
    xPlane_(0),
    thickness_(waterFlux::thickness(mesh_, dict)),
    V_(0),
    tLast_(runTime.value()),
    VLast_(0),
    writtenHeader_(false)
{
    read(dict);

    // A restart carries on from the state of the last write
    getProperty("V", V_);
    VLast_ = V_;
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
        << width_ << ", flux " << water_.alphaPhiName() << nl << endl;

    return true;
}


bool Foam::functionObjects::vofOvertopping::execute()
{
    if (!water_.hasFlux())
    {
        // No flux to integrate (postProcess on a written time, a mesh
        // utility)
        return true;
    }

    if (mesh_.changing())
    {
        findCrestFaces();
    }

    const tmp<surfaceScalarField> tflux = water_.flux();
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
    reduce(over, sumOp<scalar>());

    V_ += time_.deltaTValue()*over/thickness_;

    return true;
}


bool Foam::functionObjects::vofOvertopping::write()
{
    if (!water_.hasAlpha())
    {
        return true;    // not a VOF run (a mesh utility)
    }

    const scalar t = time_.value();
    const scalar q = (t > tLast_) ? (V_ - VLast_)/(t - tLast_) : 0;
    tLast_ = t;
    VLast_ = V_;

    Log << type() << " " << name() << ": V " << V_ << " m2 ("
        << 1000*width_*V_ << " L), q " << q << " m2/s" << nl << endl;

    if (Pstream::master() && writeToFile())
    {
        OFstream& os = file();
        if (!writtenHeader_)
        {
            writeFileHeader(os);
            writtenHeader_ = true;
        }
        writeCurrentTime(os);
        os  << token::TAB << q << token::TAB << V_
            << token::TAB << 1000*width_*V_ << endl;
    }

    setProperty("V", V_);

    return true;
}


// ************************************************************************* //
