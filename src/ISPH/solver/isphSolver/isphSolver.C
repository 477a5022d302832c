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

#include "isphSolver.H"
#include "subDictionaries.H"
#include "Time.H"
#include "IFstream.H"
#include "uniformDimensionedFields.H"
#include "fluidRegions.H"
#include "vtkParticleOutput.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(isphSolver, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::isphSolver::dictIO
(
    const word& name,
    const fileName& instance
) const
{
    return IOobject
    (
        name,
        instance,
        runTime_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
}


Foam::scalar Foam::isphSolver::fallSpeed() const
{
    // sqrt(2 |g| H) over the height of the walls; without gravity or walls
    // no speed is implausible
    const boundBox& bb = walls_.bounds();
    const scalar gH = bb.valid() ? mag(g_)*bb.span().z() : 0;

    return gH > VSMALL ? std::sqrt(2*gH) : GREAT;
}


void Foam::isphSolver::checkRestartSpacing() const
{
    const scalar d0Run = timeControl_.restartSpacing();
    if (d0Run > 0 && mag(d0Run - d0_) > 1e-9*d0_)
    {
        FatalIOErrorInFunction(geometryDict_)
            << "Entry 'd0' " << d0_ << " differs from the d0 " << d0Run
            << " of the run that wrote time " << runTime_.timeName()
            << " (" << runTime_.timePath()/"uniform"/"isphState" << "): a"
            << " particle carries the water of a d0 x d0 square, so the"
            << " read particles would hold (" << d0_ << "/" << d0Run
            << ")^2 of their water.  Set d0 back to " << d0Run << ", or"
            << " start the case again from time 0 with the new d0"
            << exit(FatalIOError);
    }
}


Foam::vector Foam::isphSolver::readGravity() const
{
    uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            runTime_.constant(),
            runTime_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    // constant/g as a dictionary, for the file and line of an error
    auto gDict = [&g]()
    {
        IFstream is(g.objectPath());
        return dictionary(is);
    };
    if (g.dimensions() != dimAcceleration)
    {
        FatalIOErrorInFunction(gDict())
            << "Entry 'dimensions' of g is " << g.dimensions()
            << ", not those of an acceleration " << dimAcceleration
            << exit(FatalIOError);
    }
    if (mag(g.value().y()) > SMALL)
    {
        FatalIOErrorInFunction(gDict())
            << "Entry 'value' of g " << g.value() << " has a y component:"
            << " the solver is 2D in the x-z plane, g is (g_x 0 g_z)"
            << exit(FatalIOError);
    }
    if (!std::isfinite(mag(g.value())))
    {
        FatalIOErrorInFunction(gDict())
            << "Entry 'value' of g " << g.value() << " is not finite"
            << exit(FatalIOError);
    }

    return vector(g.value().x(), 0, g.value().z());
}


void Foam::isphSolver::createParticles()
{
    List<pointField> bodyPolygons(bodies_.size());
    forAll(bodyPolygons, bodyI)
    {
        bodyPolygons[bodyI] = bodies_[bodyI].polygon();
    }

    const pointField pts
    (
        fluidRegions::generate
        (
            requiredSubDict(geometryDict_, "fluid"),
            d0_,
            walls_,
            bodyPolygons
        )
    );

    particles_.reset(pts);

    Info<< "Created " << pts.size() << " fluid particles from "
        << geometryDict_.name() << " (d0 = " << d0_ << ')' << nl << endl;
}


void Foam::isphSolver::printStages() const
{
    Info<< "Stages: neighbour search, mirror boundaries ("
        << walls_.segments().size() << " wall segments, "
        << walls_.corners().size() << " corners), predictor (viscosity"
        << (nu_ > 0 ? " on" : " off") << ", turbulence "
        << (turbulence_->active() ? "SPS" : "laminar")
        << "), free surface, PPE, corrector ("
        << corrector_.gradient().name() << " pressure gradient)"
        << (shifting_->active() ? ", particle shifting (Fickian)" : "")
        << (bodyCoupling_.active() ? ", bodies" : "")
        << nl
        << "Kernel h = " << kernel_->h() << ", support "
        << kernel_->support() << ", particle mass "
        << particles_.mass() << " per unit width" << nl
        << "Unstable if the time step falls below "
        << timeControl_.minDeltaT() << " s or a particle moves faster than "
        << timeControl_.maxSpeed() << " m/s (timeStep/maxSpeed)" << nl
        << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::isphSolver::isphSolver(Time& runTime)
:
    regIOobject
    (
        IOobject
        (
            "isphSolver",
            runTime.timeName(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    runTime_(runTime),
    isphProperties_(dictIO("isphProperties", runTime.constant())),
    geometryDict_(dictIO("geometryDict", runTime.constant())),
    isphSchemes_(dictIO("isphSchemes", runTime.system())),
    isphSolution_(dictIO("isphSolution", runTime.system())),
    g_(readGravity()),
    rho_(isphProperties_.getCheck<scalar>("rho", scalarMinMax::ge(VSMALL))),
    nu_(isphProperties_.getCheck<scalar>("nu", scalarMinMax::ge(0))),
    d0_(geometryDict_.getCheck<scalar>("d0", scalarMinMax::ge(VSMALL))),
    bodies_(runTime, optionalSubDict(geometryDict_, "bodies"), g_),
    walls_
    (
        requiredSubDict(geometryDict_, "walls"),
        bodies_.polylines(),
        bodies_.splits()
    ),
    kernel_
    (
        SPHKernel::New(optionalSubDict(isphSchemes_, "kernel"), d0_)
    ),
    particles_
    (
        runTime,
        isphProperties_.getOrDefault<word>("cloud", "particles"),
        d0_,
        rho_
    ),
    cells_(),
    mirrors_(),
    neighbours_(),
    turbulence_
    (
        isphTurbulenceModel::New
        (
            optionalSubDict(isphProperties_, "turbulence")
        )
    ),
    predictor_(rho_, nu_),
    freeSurface_
    (
        optionalSubDict(isphSchemes_, "freeSurface"),
        kernel_->support()/d0_
    ),
    pressure_
    (
        runTime,
        isphSchemes_,
        requiredSubDict(isphSolution_, "p"),
        kernel_(),
        d0_,
        particles_.volume()
    ),
    bodyCoupling_
    (
        bodies_,
        optionalSubDict(geometryDict_, "bodies"),
        g_,
        rho_
    ),
    corrector_(g_, rho_, isphSchemes_),
    shifting_
    (
        particleShifting::New(optionalSubDict(isphSchemes_, "shifting"))
    ),
    wallPutBack_(),
    timeControl_
    (
        runTime,
        optionalSubDict(isphSolution_, "timeStep"),
        fallSpeed()
    ),
    monitor_(runTime, timeControl_),
    energy_(optionalSubDict(isphSolution_, "timeStep")),
    sink_(optionalSubDict(geometryDict_, "sinks")),
    vtk_
    (
        new vtkParticleOutput
        (
            runTime,
            particles_.name(),
            optionalSubDict(isphSolution_, "output")
        )
    ),
    minPressure_
    (
        // a clip above 0 would push on still water's surface
        isphSchemes_.getCheckOrDefault<scalar>
        (
            "minPressure", 0, scalarMinMax(-GREAT, 0)
        )
    ),
    checkParticles_(isphSolution_.getOrDefault<bool>("checkParticles", false)),
    order_(),
    stats_(),
    stageTimes_(),
    threadGovernor_(optionalSubDict(isphSolution_, "threads"))
{
    timeControl_.setSpacing(d0_);

    // The bodies against each other and the walls
    bodies_.check
    (
        optionalSubDict(geometryDict_, "bodies"),
        requiredSubDict(geometryDict_, "walls"),
        walls_
    );

    // A laminar viscosity whose time step limit cannot reach endTime
    const scalar dtViscous = timeControl_.viscousLimit(nu_, kernel_->h());
    const scalar nSteps =
        (runTime.endTime().value() - runTime.value())/dtViscous;
    if
    (
        timeControl_.adjustTimeStep()
     && (nSteps > maxViscousSteps || dtViscous < timeControl_.minDeltaT())
    )
    {
        FatalIOErrorInFunction(isphProperties_)
            << "Entry 'nu' " << nu_ << " m2/s: its time step limit"
            << " viscousNumber h^2/nu = " << dtViscous << " s (h = "
            << kernel_->h() << " m) takes " << nSteps << " steps to endTime "
            << runTime.endTime().value() << ", more than "
            << maxViscousSteps << " (or the step is below minDeltaT "
            << timeControl_.minDeltaT() << " s).  Check the units of nu"
            << " (water: 1e-6 m2/s) or use a coarser d0"
            << exit(FatalIOError);
    }

    // Put the walls of the bodies where the bodies are
    bodies_.attach(walls_);

    if (particles_.found())
    {
        // Inside the walls' bounds, grown by a support: a particle may lie
        // on a wall, and the mirrors of a wall reach a support beyond it
        boundBox bounds(walls_.bounds());
        bounds.min() -= vector::one*2*kernel_->h();
        bounds.max() += vector::one*2*kernel_->h();
        particles_.checkValues(bounds);
        checkRestartSpacing();

        Info<< "Read " << particles_.size() << " fluid particles of cloud "
            << particles_.name() << " at time " << runTime.timeName()
            << nl << endl;
    }
    else
    {
        createParticles();
        sink_.checkEmpty(particles_.position());
    }

    printStages();

    // Initial state: flags, warm-start pressures and Courant number
    update();
}


Foam::isphSolver::~isphSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::isphSolver::setDeltaT()
{
    scalar Umax = 0;
    const vectorField& U = particles_.U();
    #pragma omp parallel for schedule(static) reduction(max:Umax)
    for (label i = 0; i < U.size(); ++i)
    {
        Umax = std::max(Umax, mag(U[i]));
    }

    timeControl_.setDeltaT
    (
        Umax,
        nu_ + turbulence_->nutMax(),
        d0_,
        kernel_->h()
    );
}


void Foam::isphSolver::update()
{
    searchNeighbours();
    detectFreeSurface();
}


void Foam::isphSolver::evolve()
{
    threadGovernor_.update();

    const scalar dt = timeControl_.deltaT();

    monitor_.checkDeltaT(particles_);

    searchNeighbours();

    // The state at the start of the step (eq. 9, and a failed step)
    monitor_.keep(particles_);

    predict(dt);

    detectFreeSurface();

    if (!solvePressure(dt))
    {
        monitor_.stop
        (
            "the PPE failed in " + Foam::name(pressure_.nFailures())
          + " consecutive steps (p/maxFailures in system/isphSolution);"
            " the last solve stopped after "
          + Foam::name(stats_.ppe.iterations) + " iterations (p/maxIter "
          + Foam::name(pressure_.solver().maxIter()) + ") at a residual of "
          + Foam::name(stats_.ppe.residual) + " (p/tolerance "
          + Foam::name(pressure_.solver().tolerance()) + ")",
            particles_
        );
    }

    correct(dt);

    shift(dt);

    moveBodies();

    putBack(dt);

    checkStability();

    // Last: a failed step above restores the state of its start
    removeLeftDomain();

    if (checkParticles_)
    {
        wallPutBack::check
        (
            walls_,
            particles_.position(),
            timeControl_.value() + timeControl_.deltaT()
        );
    }

    timeControl_.advance();
}


bool Foam::isphSolver::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber,
    IOstream::compressionType,
    const bool
) const
{
    vtk_->write(particles_, mirrors_);
    vtk_->writeWalls(walls_);
    monitor_.written(runTime_.value());
    return true;
}


void Foam::isphSolver::printStageTimes(Ostream& os) const
{
    stageTimes_.print(os);
    pressure_.printSummary(os);
}


// ************************************************************************* //
