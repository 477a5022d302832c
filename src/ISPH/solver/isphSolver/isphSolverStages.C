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

Description
    The stages of isphSolver::evolve(), in their order: each times itself
    and calls the class that does the work.

\*---------------------------------------------------------------------------*/

#include "isphSolver.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::isphSolver::searchNeighbours()
{
    const scalar support = kernel_->support();

    {
        stageTimes::timer t(stageTimes_, stageTimes::NEIGHBOURS);
        // Cell-sort the fluid so that neighbours are close in memory
        cells_.build(particles_.position(), support);
        cells_.order(particles_.size(), order_);
        particles_.reorder(order_);
    }

    {
        stageTimes::timer t(stageTimes_, stageTimes::BOUNDARIES);
        mirrors_.generate
        (
            walls_,
            particles_.position(),
            particles_.U(),
            g_,
            rho_,
            support
        );
    }

    {
        stageTimes::timer t(stageTimes_, stageTimes::NEIGHBOURS);
        cells_.build(particles_.position(), mirrors_.position(), support);
        neighbours_.build
        (
            particles_.position(),
            mirrors_,
            walls_,
            kernel_(),
            cells_
        );
    }

    stats_.nMirror = mirrors_.size();
    stats_.nPairs = neighbours_.nPairs();
}


void Foam::isphSolver::predict(const scalar dt)
{
    stageTimes::timer t(stageTimes_, stageTimes::PREDICTOR);

    predictor_.predict
    (
        dt,
        kernel_->h(),
        d0_,
        neighbours_,
        walls_,
        turbulence_(),
        mirrors_,
        particles_
    );
}


void Foam::isphSolver::detectFreeSurface()
{
    stageTimes::timer t(stageTimes_, stageTimes::FREESURFACE);

    stats_.nSurface = freeSurface_.detect
    (
        neighbours_,
        particles_.volume(),
        kernel_->W(0),
        d0_,
        particles_.position(),
        particles_.freeSurface()
    );
    freeSurface_.surfacePressure
    (
        particles_.freeSurface(), g_, rho_, d0_, pressure_.pSurface()
    );
}


bool Foam::isphSolver::solvePressure(const scalar dt)
{
    {
        stageTimes::timer t(stageTimes_, stageTimes::PPEASSEMBLY);
        pressure_.setSource
        (
            dt,
            particles_.volume(),
            neighbours_,
            mirrors_,
            particles_.U(),
            particles_.freeSurface(),
            freeSurface_
        );
    }

    scalarField& p = particles_.p();
    const scalar t = timeControl_.value();

    // Solve for the walls' current accelerations into p
    auto solve = [&]()
    {
        const bool ok = pressure_.solve
        (
            dt,
            particles_.mass(),
            rho_,
            sqr(0.1*kernel_->h()),
            stats_.nSurface,
            neighbours_,
            mirrors_,
            particles_.freeSurface(),
            particles_.origId(),
            p,
            stageTimes_
        );
        stats_.ppe = pressure_.performance();
        stats_.ppeIterationsTotal = pressure_.iterationsTotal();
        return ok;
    };

    {
        stageTimes::timer timer(stageTimes_, stageTimes::BODIES);
        bodyCoupling_.predict(t, dt, walls_, mirrors_, particles_.position());
    }

    if (!solve())
    {
        return false;
    }

    if (bodyCoupling_.active())
    {
        stageTimes::timer timer(stageTimes_, stageTimes::BODIES);
        const bool ok = bodyCoupling_.couple
        (
            t,
            dt,
            walls_,
            mirrors_,
            cells_,
            kernel_(),
            d0_,
            particles_.position(),
            p,
            solve
        );
        if (!ok)
        {
            return false;
        }
    }

    if (minPressure_ > -GREAT)
    {
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < p.size(); ++i)
        {
            p[i] = max(p[i], minPressure_);
        }
    }

    return true;
}


void Foam::isphSolver::correct(const scalar dt)
{
    stageTimes::timer t(stageTimes_, stageTimes::CORRECTOR);

    const corrector::result res = corrector_.correct
    (
        dt,
        neighbours_,
        mirrors_,
        monitor_.r0(),
        monitor_.U0(),
        particles_
    );

    stats_.surfaceContacts = surfaceWallContact::apply
    (
        d0_,
        walls_,
        particles_.freeSurface(),
        particles_.position(),
        particles_.U()
    );

    stats_.Umax = res.Umax;
    timeControl_.setAccMax(res.accMax);
    timeControl_.setSymmetricPressureSpeed(std::sqrt(res.pSymmetric/rho_));
}


void Foam::isphSolver::shift(const scalar dt)
{
    if (!shifting_->active())
    {
        return;
    }

    stageTimes::timer t(stageTimes_, stageTimes::SHIFTING);

    shifting_->shift
    (
        neighbours_,
        particles_.volume(),
        kernel_->h(),
        d0_,
        dt,
        particles_.U(),
        particles_.freeSurface(),
        freeSurface_.symmetryVector(),
        freeSurface_.symmetryThreshold(),
        particles_.position()
    );
}


void Foam::isphSolver::moveBodies()
{
    if (!bodyCoupling_.active())
    {
        return;
    }

    stageTimes::timer t(stageTimes_, stageTimes::BODIES);

    bodyCoupling_.move(timeControl_.value(), walls_);
}


void Foam::isphSolver::putBack(const scalar dt)
{
    stageTimes::timer t(stageTimes_, stageTimes::WALLPUTBACK);

    stats_.wallCorrections = wallPutBack_.apply
    (
        dt,
        d0_,
        2*kernel_->h(),
        walls_,
        monitor_.r0(),
        particles_.position(),
        particles_.U()
    );
}


void Foam::isphSolver::checkStability()
{
    stageTimes::timer t(stageTimes_, stageTimes::STABILITY);

    monitor_.checkStep(stats_.Umax, particles_);

    const scalar dt = timeControl_.deltaT();
    energy_.update(particles_, bodies_, g_, timeControl_.value() + dt, dt);
    if (energy_.exceeded())
    {
        monitor_.stop(energy_.reason(), particles_);
    }
}


void Foam::isphSolver::removeLeftDomain()
{
    stageTimes::timer t(stageTimes_, stageTimes::SINK);
    sink_.apply(walls_, kernel_->support(), particles_);
}


// ************************************************************************* //
