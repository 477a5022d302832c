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

#include "bodyPressureCoupling.H"
#include "mirrorPressures.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bodyPressureCoupling::forces
(
    const wallGeometry& walls,
    const cellList& cells,
    const mirrorParticles& mirrors,
    const SPHKernel& kernel,
    const scalar d0,
    const UList<vector>& rFluid,
    const UList<scalar>& p,
    List<vector>& F
)
{
    isph::mirrorPressures(mirrors, p, pMirror_);
    F.setSize(bodies_.size());
    forAll(F, bodyI)
    {
        F[bodyI] = bodies_.pressureForce
        (
            bodyI, walls, cells, rFluid, p, mirrors, pMirror_, kernel, d0
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyPressureCoupling::bodyPressureCoupling
(
    rigidBodies& bodies,
    const dictionary& bodiesDict,
    const vector& g,
    const scalar rho
)
:
    bodies_(bodies),
    g_(g),
    rho_(rho),
    delta_(mag(g) > SMALL ? 0.1*mag(g) : 1),
    a0_(bodies.size(), Zero),
    F0_(bodies.size(), Zero),
    K_(bodies.size(), Zero),
    p0_(),
    pMirror_()
{
    wordList coupled;
    forAll(bodies_, bodyI)
    {
        if (bodies_[bodyI].motion().coupled())
        {
            coupled.append(bodies_[bodyI].name());
        }
    }

    if (coupled.size() > 1)
    {
        FatalIOErrorInFunction(bodiesDict)
            << "Bodies " << coupled << " all have a coupled motion: the"
            << " pressure coupling solves for one coupled body only."
            << " Give the others a prescribed or fixed motion."
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bodyPressureCoupling::predict
(
    const scalar t,
    const scalar dt,
    wallGeometry& walls,
    mirrorParticles& mirrors,
    const UList<vector>& rFluid
)
{
    if (!active())
    {
        return;
    }

    forAll(a0_, bodyI)
    {
        rigidBody& b = bodies_[bodyI];
        a0_[bodyI] = b.motion().predictAcceleration(b.state(), t, dt);
        b.setWallAcceleration(walls, a0_[bodyI]);
    }
    mirrors.updatePressureOffsets(walls, rFluid, g_, rho_);
}


bool Foam::bodyPressureCoupling::couple
(
    const scalar t,
    const scalar dt,
    wallGeometry& walls,
    mirrorParticles& mirrors,
    const cellList& cells,
    const SPHKernel& kernel,
    const scalar d0,
    const UList<vector>& rFluid,
    scalarField& p,
    const ppeSolve& solve
)
{
    if (!active())
    {
        return true;
    }

    forces(walls, cells, mirrors, kernel, d0, rFluid, p, F0_);
    K_ = Zero;

    // The coupled body, while it moves (a stopped slide stays stopped)
    label coupledI = -1;
    forAll(bodies_, bodyI)
    {
        if
        (
            bodies_[bodyI].motion().coupled()
         && !bodies_[bodyI].state().stopped
        )
        {
            coupledI = bodyI;
        }
    }

    if (coupledI >= 0)
    {
        p0_ = p;
        bodies_[coupledI].setWallAcceleration(walls, a0_[coupledI] + delta_);
        mirrors.updatePressureOffsets(walls, rFluid, g_, rho_);

        if (!solve())
        {
            return false;
        }

        List<vector>& F1 = K_;
        forces(walls, cells, mirrors, kernel, d0, rFluid, p, F1);
        forAll(K_, bodyI)
        {
            K_[bodyI] = (F1[bodyI] - F0_[bodyI])/delta_;
        }
    }

    // Eq. (16) with F(a) = F0 + K (a - a0)
    scalar ratio = 0;
    forAll(a0_, bodyI)
    {
        rigidBody& b = bodies_[bodyI];
        bodyMotion::fluidForce F;
        F.F0 = F0_[bodyI];
        F.K = K_[bodyI];
        F.a0 = a0_[bodyI];
        b.motion().advance(b.state(), t, dt, b.mass(), g_, F);
        b.setForce(F(b.state().a));
        b.setWallAcceleration(walls, b.state().a);
        if (bodyI == coupledI)
        {
            ratio = (b.state().a - a0_[bodyI])/delta_;
        }
    }

    if (coupledI >= 0)
    {
        // p(a) = p0 + (a - a0)/delta (p1 - p0)
        forAll(p, i)
        {
            p[i] = p0_[i] + ratio*(p[i] - p0_[i]);
        }
    }
    mirrors.updatePressureOffsets(walls, rFluid, g_, rho_);

    return true;
}


void Foam::bodyPressureCoupling::move(const scalar t, wallGeometry& walls)
{
    forAll(bodies_, bodyI)
    {
        rigidBody& b = bodies_[bodyI];
        if (b.checkStop())
        {
            Info<< "Body " << b.name() << " has reached its stop at time "
                << t << endl;
        }
        b.moveWalls(walls);
    }
}


// ************************************************************************* //
