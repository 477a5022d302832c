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

#include "energyWatch.H"
#include "fixedOrderSum.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::energyWatch::energyWatch(const dictionary& dict)
:
    maxRise_
    (
        dict.getCheckOrDefault<scalar>
        (
            "maxEnergyRise", 0.5, scalarMinMax::ge(0)
        )
    ),
    nSteps_(0),
    workIn_(0),
    minNet_(GREAT),
    maxKinetic_(0),
    floor_(0),
    rise_(0),
    scale_(0),
    largestFraction_(0),
    largestTime_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::energyWatch::particleEnergy
(
    const particleSystem& particles,
    const vector& g,
    scalar& kinetic,
    scalar& potential
)
{
    const vectorField& r = particles.position();
    const vectorField& U = particles.U();

    scalar s[2];
    fixedOrderSums<2>
    (
        r.size(),
        [&](const label i, scalar* a)
        {
            a[0] += magSqr(U[i]);
            a[1] -= (g & r[i]);
        },
        s
    );

    kinetic = 0.5*particles.mass()*s[0];
    potential = particles.mass()*s[1];
}


void Foam::energyWatch::update
(
    const particleSystem& particles,
    const rigidBodies& bodies,
    const vector& g,
    const scalar t,
    const scalar dt
)
{
    if (maxRise_ == 0)
    {
        return;
    }

    scalar kinetic, potential;
    particleEnergy(particles, g, kinetic, potential);

    forAll(bodies, b)
    {
        const rigidBody& body = bodies[b];
        const scalar Ub = body.state().U;
        if (body.motion().coupled())
        {
            kinetic += 0.5*body.mass()*sqr(Ub);
            potential -= body.mass()*(g & body.centroid());
        }
        else
        {
            workIn_ -= (body.force() & body.motion().direction())*Ub*dt;
        }
    }

    if (nSteps_ == 0)
    {
        floor_ = particles.size()*particles.mass()*mag(g)*particles.d0();
    }
    ++nSteps_;

    const scalar net = kinetic + potential - workIn_;
    minNet_ = min(minNet_, net);
    maxKinetic_ = max(maxKinetic_, kinetic);

    rise_ = net - minNet_;
    scale_ = max(maxKinetic_, floor_);

    if (fraction() > largestFraction_)
    {
        largestFraction_ = fraction();
        largestTime_ = t;
    }
}


Foam::string Foam::energyWatch::reason() const
{
    return
        "the mechanical energy of the water and the bodies rose by "
      + Foam::name(rise_) + " J/m above its lowest, "
      + Foam::name(fraction()) + " times the largest kinetic energy of"
        " the run or M |g| d0 (" + Foam::name(scale_) + " J/m), more than"
        " timeStep/maxEnergyRise (" + Foam::name(maxRise_) + ") in"
        " system/isphSolution: the method is making energy";
}


void Foam::energyWatch::print(Ostream& os) const
{
    if (nSteps_ == 0)
    {
        return;
    }

    os  << "Energy watch: largest rise " << largestFraction_ << " (t = "
        << largestTime_ << " s), last " << fraction()
        << ", of max(largest kinetic energy, M |g| d0) = " << scale_
        << " J/m; maxEnergyRise " << maxRise_ << nl;
}


// ************************************************************************* //
