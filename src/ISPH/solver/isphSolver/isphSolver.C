/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "isphSolver.H"
#include "eigenAdaptor.H"
#include "Time.H"
#include "MinMax.H"
#include "uniformDimensionedFields.H"
#include "fluidRegions.H"
#include "sphOperators.H"
#include "vtkParticleOutput.H"

#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(isphSolver, 0);
}

const Foam::Enum<Foam::isphSolver::gradientType>
Foam::isphSolver::gradientTypeNames
({
    { gradientType::symmetric, "symmetric" },
    { gradientType::corrected, "corrected" },
    { gradientType::hybrid, "hybrid" },
    { gradientType::surfaceSymmetric, "surfaceSymmetric" },
    { gradientType::cornerCorrected, "cornerCorrected" },
});


const Foam::FixedList<Foam::word, Foam::isphSolver::nStages>
Foam::isphSolver::stageNames
({
    "neighbourSearch",
    "boundaries",
    "predictor",
    "freeSurface",
    "ppeAssembly",
    "ppeSolve",
    "corrector"
});


namespace
{

// Wall-clock timer for one stage
class stageTimer
{
    std::chrono::steady_clock::time_point start_;
    Foam::scalar& sum_;

public:

    explicit stageTimer(Foam::scalar& sum)
    :
        start_(std::chrono::steady_clock::now()),
        sum_(sum)
    {}

    ~stageTimer()
    {
        sum_ += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start_
        ).count();
    }
};

} // End anonymous namespace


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

    if (mag(g.value().y()) > SMALL)
    {
        WarningInFunction
            << "The y component of g " << g.value() << " is ignored: the"
            << " solver is 2D in the x-z plane" << endl;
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
            geometryDict_.subDict("fluid"),
            d0_,
            walls_,
            bodyPolygons
        )
    );

    particles_.reset(pts);

    Info<< "Created " << pts.size() << " fluid particles from "
        << geometryDict_.name() << " (d0 = " << d0_ << ')' << nl << endl;
}


void Foam::isphSolver::searchNeighbours()
{
    const scalar support = kernel_->support();

    {
        stageTimer t(stageTime_[NEIGHBOURS]);
        // Cell-sort the fluid so that neighbours are close in memory
        cells_.build(particles_.position(), support);
        cells_.order(particles_.size(), order_);
        particles_.reorder(order_);
    }

    {
        stageTimer t(stageTime_[BOUNDARIES]);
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
        stageTimer t(stageTime_[NEIGHBOURS]);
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
    stageTimer t(stageTime_[PREDICTOR]);

    const label n = particles_.size();
    vectorField& U = particles_.U();
    const scalar m = particles_.mass();
    const scalar eta2 = sqr(0.1*kernel_->h());

    acc_.setSize(n);
    acc_ = Zero;

    if (nu_ > 0)
    {
        isph::addLaplacianU(neighbours_, m, rho_, nu_, eta2, U, mirrors_.U(), acc_);
    }

    if (turbulence_->active())
    {
        turbulence_->addStressDivergence
        (
            neighbours_, mirrors_, walls_, m, rho_, d0_, U, mirrors_.U(), acc_
        );
    }

    // Eq. (5)
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        U[i] += dt*acc_[i];
    }

    // Mirrors follow u*
    mirrors_.updateVelocity(walls_, particles_.position(), U);
}


Foam::scalar Foam::isphSolver::latticeNumberDensity() const
{
    const label nMax = label(kernel_->support()/d0_) + 1;
    scalar sum = 0;
    for (label k = -nMax; k <= nMax; ++k)
    {
        for (label i = -nMax; i <= nMax; ++i)
        {
            sum += kernel_->W(d0_*std::sqrt(scalar(i*i + k*k)));
        }
    }
    return sum*particles_.volume();
}


void Foam::isphSolver::addDensityRelaxation(const scalar dt)
{
    // Shao & Lo (2003) / Asai et al. (2012): the source
    // gamma (n0 - n_i)/(n0 dt^2) keeps the particle density from drifting.
    // Applied where the neighbourhood is symmetric (|symmetry vector| below
    // densityRelaxationSymmetry, 0.02 by default).  The rows just under a
    // flat free surface pass that test with a truncated kernel, so the
    // source also draws them towards the surface (their number density
    // is below n0): the top rows stay packed instead of drifting apart.
    // (Restricting the source to particles without a surface particle in
    // their support lets the top rows drift and the contact line at the
    // tank walls go unstable within 1 s; tried 2026-12-14.)
    const scalarField& nd = freeSurface_.numberDensityAll();
    const vectorField& sym = freeSurface_.symmetryVector();
    const labelList& surface = particles_.freeSurface();
    const scalar coeff = densityRelaxation_/(numberDensity0_*dt);
    const label n = particles_.size();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (!surface[i] && mag(sym[i]) < densityRelaxationSymmetry_)
        {
            divU_[i] += coeff*(numberDensity0_ - nd[i]);
        }
    }
}


bool Foam::isphSolver::solvePPE(const scalar dt, const scalarField& pGuess)
{
    {
        stageTimer t(stageTime_[PPEASSEMBLY]);
        ppe_.assemble
        (
            neighbours_,
            mirrors_,
            particles_.freeSurface(),
            divU_,
            dt,
            particles_.mass(),
            rho_,
            sqr(0.1*kernel_->h()),
            pGuess,
            pSurface_
        );
    }

    {
        stageTimer t(stageTime_[PPESOLVE]);
        x_.setSize(ppe_.nRows());
        stats_.ppe = ppeSolver_->solve(ppe_, x_);
        stats_.ppeIterationsTotal += stats_.ppe.iterations;
    }

    Info<< "PPE: Solving for p, Final residual = " << stats_.ppe.residual
        << ", No Iterations " << stats_.ppe.iterations
        << " (" << ppe_.nRows() << " unknowns, "
        << stats_.nSurface << " free-surface particles)" << endl;

    if (!stats_.ppe.converged)
    {
        ++nFailures_;
        WarningInFunction
            << "PPE solve did not converge at time " << runTime_.timeName()
            << ": residual " << stats_.ppe.residual << " after "
            << stats_.ppe.iterations << " iterations (tolerance "
            << ppeSolver_->tolerance() << "); " << nFailures_
            << " consecutive failure(s) of at most " << maxFailures_ << endl;

        if (nFailures_ >= maxFailures_)
        {
            return false;
        }

        // A diverged solve is not used: the step keeps the last pressure
        bool usable = stats_.ppe.residual <= 1;
        for (const scalar xi : x_)
        {
            usable = usable && std::isfinite(xi);
        }
        if (!usable)
        {
            Info<< "PPE: the solution is not used; the step keeps the"
                << " pressure of the last step" << endl;
            forAll(x_, row)
            {
                x_[row] = ppe_.x0()[row];
            }
        }
    }
    else
    {
        nFailures_ = 0;
    }

    return true;
}


void Foam::isphSolver::mirrorPressures(const scalarField& p)
{
    const label nMirror = mirrors_.size();
    pMirror_.setSize(nMirror);

    #pragma omp parallel for schedule(static)
    for (label mi = 0; mi < nMirror; ++mi)
    {
        pMirror_[mi] = mirrors_.p(mi, p);
    }
}


Foam::List<Foam::vector> Foam::isphSolver::bodyForces(const scalarField& p)
{
    mirrorPressures(p);
    List<vector> F(bodies_.size());
    forAll(F, bodyI)
    {
        F[bodyI] = bodies_.pressureForce
        (
            bodyI, walls_, cells_, particles_.position(), p, mirrors_,
            pMirror_, kernel_(), d0_
        );
    }
    return F;
}


bool Foam::isphSolver::solvePressure(const scalar dt)
{
    const scalar V = particles_.volume();

    {
        stageTimer t(stageTime_[FREESURFACE]);
        stats_.nSurface = freeSurface_.detect
        (
            neighbours_,
            V,
            kernel_->W(0),
            d0_,
            particles_.position(),
            particles_.freeSurface()
        );
        freeSurface_.surfacePressure
        (
            particles_.freeSurface(), g_, rho_, d0_, pSurface_
        );
    }

    {
        stageTimer t(stageTime_[PPEASSEMBLY]);
        isph::divergence(neighbours_, V, particles_.U(), mirrors_.Uslip(), divU_);
        if (densityRelaxation_ > 0)
        {
            addDensityRelaxation(dt);
        }
    }

    scalarField& p = particles_.p();
    const scalar t = timeControl_.value();

    // The accelerations the bodies' walls have in the Neumann condition
    List<scalar> a0(bodies_.size());
    forAll(a0, bodyI)
    {
        a0[bodyI] =
            bodies_[bodyI].motion().predictAcceleration
            (
                bodies_[bodyI].state(), t, dt
            );
        bodies_[bodyI].setWallAcceleration(walls_, a0[bodyI]);
    }
    if (bodies_.size())
    {
        mirrors_.updatePressureOffsets(walls_, particles_.position(), g_, rho_);
    }

    if (!solvePPE(dt, p))
    {
        return false;
    }
    ppe_.scatter(x_, pSurface_, p);

    if (bodies_.size())
    {
        // F(a) = F0 + K (a - a0): the PPE is linear in the walls'
        // accelerations, so a second solve with the coupled bodies' trial
        // accelerations a0 + delta gives K, and the coupled equation of
        // motion is solved exactly (stable for light slides).  Exact for
        // one coupled body; several are perturbed together.
        const List<vector> F0(bodyForces(p));
        List<vector> K(bodies_.size(), Zero);
        const scalar delta = 0.1*mag(g_);

        // Coupled bodies still moving (a stopped slide stays stopped: its
        // motion needs no second solve)
        boolList trial(bodies_.size(), false);
        bool anyTrial = false;
        forAll(trial, bodyI)
        {
            trial[bodyI] =
                bodies_[bodyI].motion().coupled()
             && !bodies_[bodyI].state().stopped;
            anyTrial = anyTrial || trial[bodyI];
        }

        if (anyTrial)
        {
            xTrial_ = x_;
            forAll(a0, bodyI)
            {
                if (trial[bodyI])
                {
                    bodies_[bodyI].setWallAcceleration(walls_, a0[bodyI] + delta);
                }
            }
            mirrors_.updatePressureOffsets(walls_, particles_.position(), g_, rho_);

            if (!solvePPE(dt, p))
            {
                return false;
            }
            ppe_.scatter(x_, pSurface_, p);
            const List<vector> F1(bodyForces(p));
            forAll(K, bodyI)
            {
                K[bodyI] = (F1[bodyI] - F0[bodyI])/delta;
            }
        }

        List<scalar> ratio(bodies_.size(), scalar(0));
        forAll(a0, bodyI)
        {
            rigidBody& b = bodies_[bodyI];
            bodyMotion::fluidForce F;
            F.F0 = F0[bodyI];
            F.K = K[bodyI];
            F.a0 = a0[bodyI];
            b.motion().advance(b.state(), t, dt, b.mass(), g_, F);
            b.setForce(F(b.state().a));
            b.setWallAcceleration(walls_, b.state().a);
            if (trial[bodyI])
            {
                ratio[bodyI] = (b.state().a - a0[bodyI])/delta;
            }
        }

        if (anyTrial)
        {
            // p(a) = p0 + (a - a0)/delta (p1 - p0)
            scalar r = 0;
            for (const scalar ri : ratio) r = (ri != 0) ? ri : r;
            forAll(x_, row)
            {
                x_[row] = xTrial_[row] + r*(x_[row] - xTrial_[row]);
            }
            ppe_.scatter(x_, pSurface_, p);
        }
        mirrors_.updatePressureOffsets(walls_, particles_.position(), g_, rho_);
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


void Foam::isphSolver::moveBodies()
{
    for (label bodyI = 0; bodyI < bodies_.size(); ++bodyI)
    {
        rigidBody& b = bodies_[bodyI];
        if (b.checkStop())
        {
            Info<< "Body " << b.name() << " has reached its stop at time "
                << timeControl_.value() << endl;
        }
        b.moveWalls(walls_);
    }
}


void Foam::isphSolver::correct(const scalar dt)
{
    stageTimer t(stageTime_[CORRECTOR]);

    const label n = particles_.size();
    const scalarField& p = particles_.p();
    vectorField& U = particles_.U();
    vectorField& r = particles_.position();

    // Mirror pressures from the Neumann rule
    mirrorPressures(p);

    // One gradient per particle, chosen by the scheme
    const scalar m = particles_.mass();
    const scalar V = particles_.volume();
    const vectorField& sym = freeSurface_.symmetryVector();
    const scalar symMax = freeSurface_.symmetryThreshold();
    const labelList& surface = particles_.freeSurface();
    gradP_.setSize(n);

    // Largest pressure that eq. (12) acts with (its time-step limit)
    scalar pSymmetric = 0;

    #pragma omp parallel for schedule(static) reduction(max:pSymmetric)
    for (label i = 0; i < n; ++i)
    {
        bool corrected = false;
        switch (gradientType_)
        {
            case gradientType::symmetric:
                break;
            case gradientType::corrected:
                corrected = true;
                break;
            case gradientType::hybrid:
                // Corrected where the neighbourhood is asymmetric
                corrected = (mag(sym[i]) >= symMax);
                break;
            case gradientType::cornerCorrected:
            {
                // Corrected where the support holds an image blended over
                // an obtuse corner (weight below 1): there the images do
                // not complete the kernel, and eq. (12)'s error
                // 2 p_i sum_j V_j grad W_ij grows with the depth.  Eq. (12)
                // everywhere else: it conserves momentum
                const label nF = neighbours_.nFluid();
                const UList<scalar>& w = mirrors_.weight();
                for
                (
                    label pairI = neighbours_.begin(i);
                    !corrected && pairI < neighbours_.end(i);
                    ++pairI
                )
                {
                    const label j = neighbours_.j(pairI);
                    corrected = neighbours_.isMirror(j) && w[j - nF] < 1 - SMALL;
                }
                break;
            }
            case gradientType::surfaceSymmetric:
            {
                // Eq. (12) in the surface layer (the surface particles and
                // their fluid neighbours): its repulsion keeps the surface
                // particles apart, where the corrected form lets them pair
                bool layer = surface[i];
                for
                (
                    label pairI = neighbours_.begin(i);
                    !layer && pairI < neighbours_.end(i);
                    ++pairI
                )
                {
                    const label j = neighbours_.j(pairI);
                    layer = !neighbours_.isMirror(j) && surface[j];
                }
                corrected = !layer;
                break;
            }
        }

        gradP_[i] =
            corrected
          ? isph::pressureGradientCorrectedAt(neighbours_, i, V, rho_, p, pMirror_)
          : isph::pressureGradientAt(neighbours_, i, m, rho_, p, pMirror_);

        if (!corrected)
        {
            pSymmetric = std::max(pSymmetric, p[i]);
        }
    }
    timeControl_.setSymmetricPressureSpeed(std::sqrt(pSymmetric/rho_));

    scalar Umax = 0;
    scalar accMax = 0;

    // Eqs. (7), (9)
    #pragma omp parallel for schedule(static) reduction(max:Umax, accMax)
    for (label i = 0; i < n; ++i)
    {
        U[i] += dt*(g_ - gradP_[i]);
        r[i] = r0_[i] + 0.5*dt*(U0_[i] + U[i]);
        r[i].y() = 0;
        U[i].y() = 0;
        Umax = std::max(Umax, mag(U[i]));
        accMax = std::max(accMax, mag(U[i] - U0_[i])/dt);
    }

    stats_.Umax = Umax;
    timeControl_.setAccMax(accMax);
}


Foam::label Foam::isphSolver::enforceWalls(const scalar dt)
{
    const label n = particles_.size();
    vectorField& r = particles_.position();
    vectorField& U = particles_.U();
    const UList<wallGeometry::segment>& segs = walls_.segments();
    const UList<wallGeometry::corner>& corners = walls_.corners();
    const scalar gap = 0.05*d0_;
    const scalar reach2 = sqr(2*kernel_->h());

    label nCorrected = 0;
    wallHits_.setSize(walls_.names().size());
    wallHits_ = 0;

    // Back to gap on the fluid side of w, without velocity into it
    auto putBack = [&](const label i, const wallGeometry::segment& w, const scalar d)
    {
        r[i] += (gap - d)*w.n;
        const scalar Un = ((U[i] - w.Uwall) & w.n);
        if (Un < 0)
        {
            U[i] -= Un*w.n;
        }
    };

    #pragma omp parallel for schedule(static) reduction(+:nCorrected)
    for (label i = 0; i < n; ++i)
    {
        for (const wallGeometry::segment& s : segs)
        {
            // in the frame of the wall (moving bodies)
            const scalar dOld = wallGeometry::distance(s, r0_[i] + dt*s.Uwall);
            const scalar dNew = wallGeometry::distance(s, r[i]);
            if (dOld >= 0 && dNew < 0)
            {
                // Where the path crosses the wall line
                const scalar f = dOld/(dOld - dNew);
                const point x = r0_[i] + f*(r[i] - r0_[i]);
                const scalar ft = wallGeometry::foot(s, x);
                if (ft >= 0 && ft <= s.length)
                {
                    putBack(i, s, dNew);
                    ++nCorrected;
                    #pragma omp atomic
                    ++wallHits_[s.wall];
                }
            }
        }

        // Concave corners: near one the solid is all that lies behind
        // either wall line, but a particle can get there past the end of
        // both segments (a slide's front corner sweeping down its incline
        // over a particle: the crossing falls just beyond the end of the
        // front face, and the telescopic incline has shortened from under
        // it), or be put back off one line to behind the other.  Alternate
        // projections onto the fluid wedge (it is convex) put it back in.
        for (const wallGeometry::corner& c : corners)
        {
            if (c.convex || magSqr(r[i] - c.p) > reach2)
            {
                continue;
            }
            const wallGeometry::segment& A = segs[c.effA];
            const wallGeometry::segment& B = segs[c.effB];
            bool moved = false;
            for (label iter = 0; iter < 4; ++iter)
            {
                const scalar dA = wallGeometry::distance(A, r[i]);
                const scalar dB = wallGeometry::distance(B, r[i]);
                if (dA >= 0 && dB >= 0)
                {
                    break;
                }
                putBack(i, (dA < dB) ? A : B, min(dA, dB));
                moved = true;
            }
            if (moved)
            {
                ++nCorrected;
                #pragma omp atomic
                ++wallHits_[A.wall];
            }
        }
    }

    return nCorrected;
}


void Foam::isphSolver::removeLeftDomain()
{
    // The domain: the walls' bounding box, widened by a kernel support at
    // the sides and the bottom and by its own height above (splashes over
    // an open flume fall back)
    const boundBox& bb = walls_.bounds();
    if (walls_.segments().empty() || !bb.valid())
    {
        return;
    }
    const scalar support = kernel_->support();
    const scalar xMin = bb.min().x() - support;
    const scalar xMax = bb.max().x() + support;
    const scalar zMin = bb.min().z() - support;
    const scalar zMax = bb.max().z() + max(bb.span().z(), support);

    const vectorField& r = particles_.position();
    const label n = r.size();
    drop_.setSize(n);
    label nDrop = 0;

    #pragma omp parallel for schedule(static) reduction(+:nDrop)
    for (label i = 0; i < n; ++i)
    {
        const bool out =
            r[i].x() < xMin || r[i].x() > xMax
         || r[i].z() < zMin || r[i].z() > zMax
         || !std::isfinite(r[i].x()) || !std::isfinite(r[i].z());
        drop_[i] = out;
        nDrop += out;
    }

    if (nDrop)
    {
        particles_.remove(drop_);
        nLeft_ += nDrop;
        Info<< "Sink: " << nDrop << " particle(s) left the domain and were"
            << " removed (" << nLeft_ << " so far, "
            << nLeft_*particles_.volume() << " m2 of water per metre)"
            << endl;
    }
}


void Foam::isphSolver::checkParticlesInFluid() const
{
    const vectorField& r = particles_.position();
    label bad = -1;

    // Outside the walls' bounds is open air (over the flume, beyond the
    // end of a wall: splashes, water falling behind a dam), where the sink
    // takes what goes too far; behind a wall is only within them
    const boundBox& bb = walls_.bounds();

    #pragma omp parallel for schedule(static) reduction(max:bad)
    for (label i = 0; i < r.size(); ++i)
    {
        const bool within =
            r[i].x() >= bb.min().x() && r[i].x() <= bb.max().x()
         && r[i].z() >= bb.min().z() && r[i].z() <= bb.max().z();
        if (within && !walls_.inFluid(r[i]))
        {
            bad = max(bad, i);
        }
    }

    if (bad >= 0)
    {
        FatalErrorInFunction
            << "checkParticles: particle " << bad << " at " << r[bad]
            << " is behind a wall or inside a body at time "
            << timeControl_.value() + timeControl_.deltaT()
            << " (nearest wall distance "
            << walls_.nearestDistance(r[bad]) << " m)"
            << exit(FatalError);
    }
}


void Foam::isphSolver::stopUnstable(const string& reason)
{
    particles_.position() = r0_;
    particles_.U() = U0_;
    particles_.p() = p0_;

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
    bodies_(runTime, geometryDict_.subOrEmptyDict("bodies"), g_),
    walls_
    (
        geometryDict_.subDict("walls"),
        bodies_.polylines(),
        bodies_.splits()
    ),
    kernel_
    (
        SPHKernel::New(isphSchemes_.subOrEmptyDict("kernel"), d0_)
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
    freeSurface_(isphSchemes_.subOrEmptyDict("freeSurface")),
    turbulence_
    (
        isphTurbulenceModel::New(isphProperties_.subOrEmptyDict("turbulence"))
    ),
    shifting_(isphSchemes_.subOrEmptyDict("shifting")),
    ppe_(),
    ppeSolver_(ppeSolver::New(isphSolution_.subDict("p"))),
    timeControl_
    (
        runTime,
        isphSolution_.subOrEmptyDict("timeStep"),
        fallSpeed()
    ),
    vtk_
    (
        new vtkParticleOutput
        (
            runTime,
            particles_.name(),
            isphSolution_.subOrEmptyDict("output")
        )
    ),
    gradientType_
    (
        gradientTypeNames.getOrDefault
        (
            "pressureGradient",
            isphSchemes_,
            gradientType::symmetric
        )
    ),
    densityRelaxation_
    (
        isphSchemes_.getCheckOrDefault<scalar>
        (
            "densityRelaxation",
            0,
            scalarMinMax(0, 1)
        )
    ),
    densityRelaxationSymmetry_
    (
        isphSchemes_.getCheckOrDefault<scalar>
        (
            "densityRelaxationSymmetry",
            0.02,
            scalarMinMax(0, 1)
        )
    ),
    numberDensity0_(1),
    minPressure_
    (
        isphSchemes_.getOrDefault<scalar>("minPressure", 0)
    ),
    maxFailures_
    (
        isphSolution_.subDict("p").getCheckOrDefault<label>
        (
            "maxFailures",
            5,
            labelMinMax::ge(1)
        )
    ),
    nFailures_(0),
    lastWriteTime_(runTime.value()),
    checkParticles_(isphSolution_.getOrDefault<bool>("checkParticles", false)),
    wallHits_(),
    nLeft_(0),
    drop_(),
    stats_(),
    stageTime_(scalar(0))
{
    numberDensity0_ = latticeNumberDensity();

    // Put the walls of the bodies where the bodies are
    bodies_.attach(walls_);

    if (particles_.found())
    {
        Info<< "Read " << particles_.size() << " fluid particles of cloud "
            << particles_.name() << " at time " << runTime.timeName()
            << nl << endl;
    }
    else
    {
        createParticles();
    }

    Info<< "Stages: neighbour search, mirror boundaries ("
        << walls_.segments().size() << " wall segments, "
        << walls_.corners().size() << " corners), predictor (viscosity"
        << (nu_ > 0 ? " on" : " off") << ", turbulence "
        << (turbulence_->active() ? "SPS" : "laminar")
        << "), free surface, PPE, corrector"
        << (shifting_.active() ? ", particle shifting (Fickian)" : "")
        << nl
        << "Kernel h = " << kernel_->h() << ", support "
        << kernel_->support() << ", particle mass "
        << particles_.mass() << " per unit width" << nl
        << "Unstable if the time step falls below "
        << timeControl_.minDeltaT() << " s or a particle moves faster than "
        << timeControl_.maxSpeed() << " m/s (timeStep/maxSpeed)" << nl
        << endl;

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
    stats_.nSurface = freeSurface_.detect
    (
        neighbours_,
        particles_.volume(),
        kernel_->W(0),
        d0_,
        particles_.position(),
        particles_.freeSurface()
    );
}


void Foam::isphSolver::evolve()
{
    const scalar dt = timeControl_.deltaT();

    // No floating-point traps during the step: an overflow in a growing
    // instability must reach the checks below (which stop the run cleanly
    // and keep the last good state), not kill the run with SIGFPE
    eigen::fpeGuard noTraps;

    if (timeControl_.collapsed())
    {
        // Nothing of this step has been done: the state is the last one
        r0_ = particles_.position();
        U0_ = particles_.U();
        p0_ = particles_.p();
        stopUnstable
        (
            "the time step " + Foam::name(dt) + " s fell below minDeltaT"
            " (the speeds grew without bound)"
        );
    }

    searchNeighbours();

    // State at the start of the step (for eq. 9 and for a failed step)
    r0_ = particles_.position();
    U0_ = particles_.U();
    p0_ = particles_.p();

    predict(dt);

    if (!solvePressure(dt))
    {
        stopUnstable
        (
            "the PPE failed in " + Foam::name(nFailures_)
          + " consecutive steps"
        );
    }

    correct(dt);

    if (shifting_.active())
    {
        stageTimer t(stageTime_[CORRECTOR]);
        shifting_.shift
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

    moveBodies();

    stats_.wallCorrections = enforceWalls(dt);
    if (stats_.wallCorrections)
    {
        Info<< "Wall: " << stats_.wallCorrections
            << " particle(s) put back on the fluid side (";
        label nListed = 0;
        forAll(wallHits_, wallI)
        {
            if (wallHits_[wallI])
            {
                Info<< (nListed++ ? ", " : "") << walls_.names()[wallI]
                    << ' ' << wallHits_[wallI];
            }
        }
        Info<< ')' << endl;
    }


    if (!std::isfinite(stats_.Umax))
    {
        stopUnstable("non-finite velocity after the corrector");
    }

    // A runaway particle: the speed kept after the walls' put-back (the
    // one that sets the next step; the corrector's own speed of a particle
    // driven into a wall is not)
    {
        const vectorField& U = particles_.U();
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
            stopUnstable
            (
                "a particle at " + Foam::name(particles_.position()[fastest])
              + " moves at " + Foam::name(mag(U[fastest]))
              + " m/s, faster than maxSpeed ("
              + Foam::name(timeControl_.maxSpeed()) + " m/s; if such"
                " speeds are real, raise timeStep/maxSpeed in"
                " system/isphSolution)"
            );
        }
    }
    {
        bool finite = true;
        const scalarField& p = particles_.p();
        const vectorField& r = particles_.position();
        #pragma omp parallel for schedule(static) reduction(&&:finite)
        for (label i = 0; i < p.size(); ++i)
        {
            finite =
                finite && std::isfinite(p[i])
             && std::isfinite(r[i].x()) && std::isfinite(r[i].z());
        }
        if (!finite)
        {
            stopUnstable("non-finite pressure or position after the step");
        }
    }

    // Last: a failed step above restores the state of its start
    removeLeftDomain();

    if (checkParticles_)
    {
        checkParticlesInFluid();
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
    lastWriteTime_ = runTime_.value();
    return true;
}


void Foam::isphSolver::printStageTimes(Ostream& os) const
{
    scalar total = 0;
    for (const scalar t : stageTime_)
    {
        total += t;
    }
    forAll(stageNames, stagei)
    {
        os  << "    " << stageNames[stagei] << " "
            << stageTime_[stagei] << " s ("
            << 100*stageTime_[stagei]/max(total, VSMALL) << " %)" << nl;
    }
}


// ************************************************************************* //
