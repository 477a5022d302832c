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

#include "stabilityMonitor.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stabilityMonitor::stabilityMonitor
(
    Time& runTime,
    const isphTimeControl& timeControl
)
:
    runTime_(runTime),
    timeControl_(timeControl),
    r0_(),
    U0_(),
    p0_(),
    lastWriteTime_(runTime.value())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stabilityMonitor::keep(const particleSystem& particles)
{
    r0_ = particles.position();
    U0_ = particles.U();
    p0_ = particles.p();
}


void Foam::stabilityMonitor::checkDeltaT(particleSystem& particles)
{
    if (timeControl_.collapsed())
    {
        // Nothing of this step has been done: the state is the last one
        keep(particles);
        stop
        (
            "the time step " + Foam::name(timeControl_.deltaT())
          + " s fell below minDeltaT ("
          + Foam::name(timeControl_.minDeltaT()) + " s,"
            " timeStep/minDeltaT in system/isphSolution); it was set by "
          + timeControl_.limitingEntry(),
            particles
        );
    }
}


void Foam::stabilityMonitor::checkStep
(
    const scalar UmaxCorrector,
    particleSystem& particles
)
{
    if (!std::isfinite(UmaxCorrector))
    {
        stop("non-finite velocity after the corrector", particles);
    }

    // A runaway particle
    const vectorField& U = particles.U();
    scalar magSqrUmax = 0;
    #pragma omp parallel for schedule(static) reduction(max:magSqrUmax)
    for (label i = 0; i < U.size(); ++i)
    {
        magSqrUmax = std::max(magSqrUmax, magSqr(U[i]));
    }
    if (magSqrUmax > sqr(timeControl_.maxSpeed()))
    {
        label fastest = 0;
        forAll(U, i)
        {
            if (magSqr(U[i]) > magSqr(U[fastest]))
            {
                fastest = i;
            }
        }
        stop
        (
            "a particle at " + Foam::name(particles.position()[fastest])
          + " moves at " + Foam::name(mag(U[fastest]))
          + " m/s, faster than maxSpeed ("
          + Foam::name(timeControl_.maxSpeed()) + " m/s; if such"
            " speeds are real, raise timeStep/maxSpeed in"
            " system/isphSolution)",
            particles
        );
    }

    bool finite = true;
    const scalarField& p = particles.p();
    const vectorField& r = particles.position();
    #pragma omp parallel for schedule(static) reduction(&&:finite)
    for (label i = 0; i < p.size(); ++i)
    {
        finite =
            finite && std::isfinite(p[i])
         && std::isfinite(r[i].x()) && std::isfinite(r[i].z());
    }
    if (!finite)
    {
        stop("non-finite pressure or position after the step", particles);
    }
}


void Foam::stabilityMonitor::stop
(
    const string& reason,
    particleSystem& particles
)
{
    particles.position() = r0_;
    particles.U() = U0_;
    particles.p() = p0_;

    scalar Umax = 0;
    forAll(U0_, i)
    {
        Umax = max(Umax, mag(U0_[i]));
    }

    // Before the write below replaces it
    const scalar tLastWrite = lastWriteTime_;

    const scalar tOld = timeControl_.value();
    runTime_.setTime(tOld, runTime_.timeIndex() - 1);
    runTime_.writeNow();

    FatalErrorInFunction
        << "The run went unstable at time " << tOld + timeControl_.deltaT()
        << ": " << reason.c_str() << nl
        << "    The time step " << timeControl_.deltaT() << " s was set by "
        << timeControl_.limitingEntry().c_str() << nl
        << "    The state before the failing step (time "
        << runTime_.timeName() << ", largest speed " << Umax
        << " m/s) has been written; restart from it"
        << " with a smaller maxCo, deltaT or maxDeltaT, or choose the"
        << " sparseLU PPE solver." << nl
        << "    An instability that grew over several steps has already"
        << " disturbed that state: then delete it and restart from the last"
        << " regular write (time " << tLastWrite << ")"
        << exit(FatalError);
}


// ************************************************************************* //

