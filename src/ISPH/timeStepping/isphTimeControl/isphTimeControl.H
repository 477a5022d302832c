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
-------------------------------------------------------------------------------
Class
    Foam::isphTimeControl

Description
    Variable time step with OpenFOAM's adjustTimeStep semantics, and the
    exact stepping state that a restart needs.

    From system/controlDict: deltaT (first step, or the fixed step when
    adjustTimeStep is off), adjustTimeStep, maxCo, maxDeltaT, writeControl
    and writeInterval.  From the timeStep dictionary of system/isphSolution:

    \verbatim
    timeStep
    {
        viscousNumber   0.125;  // dt <= viscousNumber h^2/nu
        forceNumber     0.25;   // dt <= forceNumber sqrt(h/|a|max)
        pressureNumber  0.1;    // dt <= pressureNumber h/sqrt(p/rho), eq. (12)
        minDeltaT       1e-8;   // a smaller step means the run went unstable
        maxSpeed        50;     // so does a faster particle [m/s]
    }
    \endverbatim

    maxSpeed defaults to ten times sqrt(2 |g| H), the speed of a fall over
    the height H of the walls' bounding box: no wave, jet or splash driven
    by gravity comes near it, while a particle flung out of the fluid by an
    instability passes it within a few steps (the stability monitor then
    stops the run instead of letting the time step shrink with that
    particle's speed).  Cases that drive bodies faster than that set it.

    Limits: Courant number Co = |U|max dt/d0 <= maxCo, the viscous and the
    force limit, and the pressure limit of eq. (12): where a particle's
    pressure gradient is the symmetric form, its own pressure p_i pushes it
    from its neighbours like a spring of stiffness about p_i/(rho h^2), so
    the lattice oscillates at a frequency of about sqrt(p_i/rho)/h and the
    explicit position update lets the highest mode (rows moving alternately
    up and down) grow once dt sqrt(p/rho)/h exceeds about 0.15
    (tests/verification/pressureLimit; doc/numerics.md).  p is the largest
    pressure of the particles that used eq. (12) in the last step (with
    surfaceSymmetric, the surface layer's; the debug switch of
    pressureGradientScheme names the particle).

    As in OpenFOAM's setDeltaT.H the step grows by at most 10 % of the
    allowed factor and never by more than 20 %, and with writeControl
    adjustableRunTime it is shortened to land on write times.

    The state (time, deltaT, time index, the largest acceleration of the
    last step) is written with full precision as <time>/uniform/isphState
    and read back on restart, so that a continued run repeats the steps of
    an uninterrupted one bit for bit (OpenFOAM's own uniform/time holds
    deltaT at writePrecision only).

SourceFiles
    isphTimeControl.C

\*---------------------------------------------------------------------------*/

#ifndef isphTimeControl_H
#define isphTimeControl_H

#include "regIOobject.H"
#include "dictionary.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                       Class isphTimeControl Declaration
\*---------------------------------------------------------------------------*/

class isphTimeControl
:
    public regIOobject
{
    // Private Data

        Time& runTime_;

        // Controls

            bool adjustTimeStep_;
            scalar maxCo_;
            scalar maxDeltaT_;
            scalar minDeltaT_;
            scalar maxSpeed_;
            scalar viscousNumber_;
            scalar forceNumber_;
            scalar pressureNumber_;
            bool adjustableRunTime_;
            scalar writeInterval_;

        // State (restart)

            //- Exact time
            scalar time_;

            //- Step used by the last step (the next starts from it)
            scalar deltaT_;

            //- Steps taken since the run began (all restarts included)
            label timeIndex_;

            //- Largest particle acceleration of the last step
            scalar accMax_;

            //- sqrt(p/rho) for the largest pressure of the particles whose
            //  gradient was eq. (12) in the last step
            scalar symmetricPressureSpeed_;

        //- Courant number of the current step
        scalar CoNum_;

        //- The limit that set the current step, and its speed, viscosity
        //  or acceleration (for the messages of an unstable stop)
        enum class stepLimit
        {
            fixed, courant, viscous, force, pressure, maxDeltaT, count
        };
        stepLimit limit_;
        scalar limitValue_;

        //- Steps of this run set by each limit (printLimits)
        FixedList<label, label(stepLimit::count)> stepsByLimit_;

        //- Particle spacing of the run (written with the state), and the
        //  one the restart state was written with (-1: not stated)
        scalar d0_;
        scalar restartD0_;

        //- True when the state was read from the start time
        bool restarted_;


public:

    //- Runtime type information
    TypeName("isphTimeControl");


    // Constructors

        //- Construct from the controlDict of runTime and the timeStep
        //  dictionary; fallSpeed (sqrt(2 |g| H), H the height of the
        //  domain) scales the default of maxSpeed
        isphTimeControl
        (
            Time& runTime,
            const dictionary& dict,
            const scalar fallSpeed
        );


    //- Destructor
    virtual ~isphTimeControl() = default;


    // Member Functions

        //- Choose the next step for the largest speed and viscosity,
        //  print the Courant number and set it on runTime (no further
        //  adjustment by Time)
        void setDeltaT
        (
            const scalar Umax,
            const scalar nuMax,
            const scalar d0,
            const scalar h
        );

        //- Advance the exact time by the step (after ++runTime)
        void advance();

        //- Record the largest acceleration of the step just taken
        void setAccMax(const scalar a)
        {
            accMax_ = a;
        }

        //- Record sqrt(p/rho) of the largest pressure that eq. (12) used
        //  in the step just taken (0: eq. (12) was not used)
        void setSymmetricPressureSpeed(const scalar c)
        {
            symmetricPressureSpeed_ = c;
        }

        scalar value() const
        {
            return time_;
        }

        scalar deltaT() const
        {
            return deltaT_;
        }

        label timeIndex() const
        {
            return timeIndex_;
        }

        scalar CoNum() const
        {
            return CoNum_;
        }

        //- The limit that set the current step: its name and entries
        string limitingEntry() const;

        //- The number of steps of this run that each limit set, e.g.
        //  "Courant 812 (81.2 %), viscous 188 (18.8 %)"
        void printLimits(Ostream& os) const;

        //- The viscous limit viscousNumber h^2/nu of the step
        scalar viscousLimit(const scalar nu, const scalar h) const
        {
            return nu > 0 ? viscousNumber_*h*h/nu : GREAT;
        }

        //- True when the step has fallen below minDeltaT
        bool collapsed() const
        {
            return deltaT_ < minDeltaT_;
        }

        scalar minDeltaT() const
        {
            return minDeltaT_;
        }

        //- Above this speed a particle is running away (an instability)
        scalar maxSpeed() const
        {
            return maxSpeed_;
        }

        //- The case's particle spacing, written with the state
        void setSpacing(const scalar d0)
        {
            d0_ = d0;
        }

        //- The particle spacing of the run that wrote the restart state
        //  (-1 when it does not say)
        scalar restartSpacing() const
        {
            return restartD0_;
        }

        bool adjustTimeStep() const
        {
            return adjustTimeStep_;
        }

        bool restarted() const
        {
            return restarted_;
        }

        //- Write the state
        virtual bool writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
