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

#include "isphTimeControl.H"
#include "Time.H"
#include "MinMax.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(isphTimeControl, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::isphTimeControl::isphTimeControl
(
    Time& runTime,
    const dictionary& dict,
    const scalar fallSpeed
)
:
    regIOobject
    (
        IOobject
        (
            "isphState",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    runTime_(runTime),
    adjustTimeStep_
    (
        runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false)
    ),
    maxCo_
    (
        runTime.controlDict().getCheckOrDefault<scalar>
        (
            "maxCo",
            0.2,
            scalarMinMax(VSMALL, 10)
        )
    ),
    maxDeltaT_
    (
        runTime.controlDict().getCheckOrDefault<scalar>
        (
            "maxDeltaT",
            GREAT,
            scalarMinMax::ge(VSMALL)
        )
    ),
    minDeltaT_
    (
        dict.getCheckOrDefault<scalar>("minDeltaT", 1e-8, scalarMinMax::ge(0))
    ),
    maxSpeed_
    (
        dict.getCheckOrDefault<scalar>
        (
            "maxSpeed",
            10*fallSpeed,
            scalarMinMax::ge(VSMALL)
        )
    ),
    viscousNumber_
    (
        dict.getCheckOrDefault<scalar>
        (
            "viscousNumber",
            0.125,
            scalarMinMax(VSMALL, 1)
        )
    ),
    forceNumber_
    (
        dict.getCheckOrDefault<scalar>
        (
            "forceNumber",
            0.25,
            scalarMinMax(VSMALL, 1)
        )
    ),
    pressureNumber_
    (
        dict.getCheckOrDefault<scalar>
        (
            "pressureNumber",
            0.1,
            scalarMinMax::ge(VSMALL)
        )
    ),
    adjustableRunTime_
    (
        runTime.controlDict().getOrDefault<word>("writeControl", "timeStep")
     == "adjustableRunTime"
    ),
    writeInterval_
    (
        runTime.controlDict().getOrDefault<scalar>("writeInterval", GREAT)
    ),
    time_(runTime.value()),
    deltaT_(runTime.deltaTValue()),
    timeIndex_(runTime.timeIndex()),
    accMax_(0),
    symmetricPressureSpeed_(0),
    CoNum_(0),
    limit_(stepLimit::fixed),
    limitValue_(0),
    stepsByLimit_(Zero),
    d0_(-1),
    restartD0_(-1),
    restarted_(false)
{
    if (runTime.deltaTValue() <= 0)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Entry 'deltaT' must be positive, found "
            << runTime.deltaTValue() << exit(FatalIOError);
    }

    if (headerOk())
    {
        const dictionary state(readStream(typeName));
        close();

        time_ = state.get<scalar>("time");
        deltaT_ = state.getCheck<scalar>("deltaT", scalarMinMax::ge(VSMALL));
        restartD0_ = state.getOrDefault<scalar>("d0", -1);

        // The exact time against the folder's name (rounded to
        // timePrecision digits)
        const scalar tFolder = runTime.value();
        if
        (
            !std::isfinite(time_)
         || mag(time_ - tFolder) > 1e-5*max(scalar(1), mag(tFolder))
        )
        {
            FatalIOErrorInFunction(state)
                << "Entry 'time' " << time_ << " of " << objectPath()
                << " does not match its time folder " << runTime.timeName()
                << ": the state belongs to another time.  Restart from a"
                << " time whose folder and state agree"
                << exit(FatalIOError);
        }
        timeIndex_ = state.get<label>("timeIndex");
        accMax_ = state.get<scalar>("accMax");
        symmetricPressureSpeed_ =
            state.getOrDefault<scalar>("symmetricPressureSpeed", 0);
        restarted_ = true;

        if (!adjustTimeStep_)
        {
            deltaT_ = runTime.controlDict().get<scalar>("deltaT");
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::isphTimeControl::setDeltaT
(
    const scalar Umax,
    const scalar nuMax,
    const scalar d0,
    const scalar h
)
{
    if (adjustTimeStep_)
    {
        // The smallest of the limits, and which one it is (its message is
        // made only when a run stops: limitingEntry)
        scalar dtLimit = maxCo_*d0/max(Umax, VSMALL);
        limit_ = stepLimit::courant;
        limitValue_ = Umax;
        auto limit = [&dtLimit, this]
        (
            const scalar dt,
            const stepLimit which,
            const scalar value
        )
        {
            if (dt < dtLimit)
            {
                dtLimit = dt;
                limit_ = which;
                limitValue_ = value;
            }
        };
        if (nuMax > 0)
        {
            limit(viscousNumber_*h*h/nuMax, stepLimit::viscous, nuMax);
        }
        if (accMax_ > 0)
        {
            limit
            (
                forceNumber_*std::sqrt(h/accMax_), stepLimit::force, accMax_
            );
        }
        if (symmetricPressureSpeed_ > 0)
        {
            limit
            (
                pressureNumber_*h/symmetricPressureSpeed_,
                stepLimit::pressure,
                symmetricPressureSpeed_
            );
        }

        // As OpenFOAM's setDeltaT.H
        const scalar fact = dtLimit/deltaT_;
        const scalar deltaTFact = min(min(fact, 1 + 0.1*fact), 1.2);
        scalar dt = deltaTFact*deltaT_;
        if (dt > maxDeltaT_)
        {
            dt = maxDeltaT_;
            limit_ = stepLimit::maxDeltaT;
            limitValue_ = maxDeltaT_;
        }

        // Land on write times (as Time::adjustDeltaT, from the exact time)
        if (adjustableRunTime_ && writeInterval_ < GREAT)
        {
            const scalar k = std::floor(time_/writeInterval_ + 1e-6);
            const scalar toNext = max((k + 1)*writeInterval_ - time_, 0);
            const scalar nSteps = toNext/dt;
            if (nSteps < labelMax)
            {
                // Rounded up (as Time::adjustDeltaT): the landing step is
                // never more than 1 % longer than the stability limits allow
                const label nStepsToNext = label(max(nSteps, 1) + 0.99);
                const scalar newDt = toNext/nStepsToNext;
                dt = (newDt >= dt) ? min(newDt, 2*dt) : max(newDt, 0.2*dt);
            }
        }

        deltaT_ = dt;
    }

    ++stepsByLimit_[label(limit_)];
    CoNum_ = Umax*deltaT_/d0;

    Info<< "Courant Number max: " << CoNum_ << nl
        << "deltaT = " << deltaT_ << endl;

    runTime_.setDeltaT(deltaT_, false);
}


Foam::string Foam::isphTimeControl::limitingEntry() const
{
    switch (limit_)
    {
        case stepLimit::courant:
            return
                "the Courant limit (maxCo in system/controlDict: the largest"
                " speed " + Foam::name(limitValue_) + " m/s)";
        case stepLimit::viscous:
            return
                "the viscous limit (timeStep/viscousNumber in"
                " system/isphSolution, nu " + Foam::name(limitValue_)
              + " m2/s, nu in constant/isphProperties or the SPS eddy"
                " viscosity)";
        case stepLimit::force:
            return
                "the force limit (timeStep/forceNumber in"
                " system/isphSolution: the largest acceleration "
              + Foam::name(limitValue_) + " m/s2)";
        case stepLimit::pressure:
            return
                "the pressure limit (timeStep/pressureNumber in"
                " system/isphSolution)";
        case stepLimit::maxDeltaT:
            return "maxDeltaT in system/controlDict";
        default:
            return "deltaT in system/controlDict (adjustTimeStep off)";
    }
}


void Foam::isphTimeControl::printLimits(Ostream& os) const
{
    // In the order of stepLimit
    static const char* names[label(stepLimit::count)] =
    {
        "deltaT (fixed)", "Courant", "viscous", "force", "pressure",
        "maxDeltaT"
    };

    label nSteps = 0;
    for (const label n : stepsByLimit_)
    {
        nSteps += n;
    }

    os  << "Time step set by:";
    bool first = true;
    forAll(stepsByLimit_, i)
    {
        if (stepsByLimit_[i] > 0)
        {
            os  << (first ? " " : ", ") << names[i] << ' ' << stepsByLimit_[i]
                << " (" << 0.1*std::round(1000.0*stepsByLimit_[i]/nSteps)
                << " %)";
            first = false;
        }
    }
    os  << (first ? " (no step)" : "") << nl;
}


void Foam::isphTimeControl::advance()
{
    time_ += deltaT_;
    ++timeIndex_;
}


bool Foam::isphTimeControl::writeData(Ostream& os) const
{
    const auto oldPrecision = os.precision(17);

    os.writeEntry("time", time_);
    os.writeEntry("deltaT", deltaT_);
    os.writeEntry("timeIndex", timeIndex_);
    os.writeEntry("accMax", accMax_);
    os.writeEntry("symmetricPressureSpeed", symmetricPressureSpeed_);
    if (d0_ > 0)
    {
        os.writeEntry("d0", d0_);
    }

    os.precision(oldPrecision);
    return os.good();
}


// ************************************************************************* //
