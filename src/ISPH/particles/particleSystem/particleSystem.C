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

#include "particleSystem.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleSystem, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::particleSystem::fieldIO(const word& name) const
{
    return IOobject
    (
        name,
        time().timeName(),
        *this,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    );
}


template<class Type>
void Foam::particleSystem::permute
(
    Field<Type>& fld,
    Field<Type>& scratch,
    const labelUList& newToOld
)
{
    const label n = newToOld.size();
    if (scratch.size() < n)
    {
        scratch.setSize(n);
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scratch[i] = fld[newToOld[i]];
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        fld[i] = scratch[i];
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleSystem::particleSystem
(
    const Time& runTime,
    const word& cloudName,
    const scalar d0,
    const scalar rho
)
:
    cloud(runTime, cloudName),
    d0_(d0),
    rho_(rho),
    position_(fieldIO("position")),
    U_(fieldIO("U")),
    p_(fieldIO("p")),
    freeSurface_(fieldIO("freeSurface")),
    origId_(fieldIO("origId"))
{
    if (found())
    {
        checkConsistency();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleSystem::checkConsistency() const
{
    const label n = position_.size();

    if
    (
        U_.size() != n || p_.size() != n
     || freeSurface_.size() != n || origId_.size() != n
    )
    {
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, position_.objectPath()
        )
            << "Particle fields of cloud " << name() << " in "
            << time().timePath()/cloud::prefix/name()
            << " have different sizes: position " << n
            << ", U " << U_.size() << ", p " << p_.size()
            << ", freeSurface " << freeSurface_.size()
            << ", origId " << origId_.size() << nl
            << "    Remove the directory to regenerate the particles"
            << exit(FatalIOError);
    }
}


void Foam::particleSystem::checkValues(const boundBox& bounds) const
{
    // The first bad entry of a field, and what is wrong with it
    auto refuse = [this](const regIOobject& fld, const label i,
                         const string& what)
    {
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, fld.objectPath()
        )
            << "Entry " << i << " of " << fld.name() << " (cloud " << name()
            << ") is " << what.c_str() << ": the particles written at time "
            << time().timeName() << " cannot be trusted.  Restart from an"
            << " earlier time, or remove the time folder"
            << exit(FatalIOError);
    };

    forAll(position_, i)
    {
        const vector& r = position_[i];
        if (!std::isfinite(r.x()) || !std::isfinite(r.z()))
        {
            refuse(position_, i, "not finite");
        }
        if (!bounds.contains(r))
        {
            refuse
            (
                position_, i,
                Foam::name(r) + ", outside the walls' bounds "
              + Foam::name(bounds.min()) + " " + Foam::name(bounds.max())
            );
        }
    }
    forAll(U_, i)
    {
        if (!std::isfinite(magSqr(U_[i])))
        {
            refuse(U_, i, "not finite");
        }
    }
    forAll(p_, i)
    {
        if (!std::isfinite(p_[i]))
        {
            refuse(p_, i, "not finite");
        }
    }
}


void Foam::particleSystem::reset(const UList<vector>& points)
{
    const label n = points.size();

    position_ = points;
    U_.setSize(n);
    U_ = Zero;
    p_.setSize(n);
    p_ = 0;
    freeSurface_.setSize(n);
    freeSurface_ = 0;
    origId_ = identity(n);
}


void Foam::particleSystem::reorder(const labelUList& newToOld)
{
    permute(position_, vectorScratch_, newToOld);
    permute(U_, vectorScratch_, newToOld);
    permute(p_, scalarScratch_, newToOld);
    permute(freeSurface_, labelScratch_, newToOld);
    permute(origId_, labelScratch_, newToOld);
}


void Foam::particleSystem::remove(const boolUList& drop)
{
    label n = 0;
    forAll(position_, i)
    {
        if (!drop[i])
        {
            position_[n] = position_[i];
            U_[n] = U_[i];
            p_[n] = p_[i];
            freeSurface_[n] = freeSurface_[i];
            origId_[n] = origId_[i];
            ++n;
        }
    }
    position_.setSize(n);
    U_.setSize(n);
    p_.setSize(n);
    freeSurface_.setSize(n);
    origId_.setSize(n);
}


void Foam::particleSystem::writeObjects(objectRegistry& obr) const
{
    cloud::createIOField<vector>("position", size(), obr) = position_;
    cloud::createIOField<vector>("U", size(), obr) = U_;
    cloud::createIOField<scalar>("p", size(), obr) = p_;
    cloud::createIOField<label>("freeSurface", size(), obr) = freeSurface_;
    cloud::createIOField<label>("origId", size(), obr) = origId_;
}


// ************************************************************************* //
