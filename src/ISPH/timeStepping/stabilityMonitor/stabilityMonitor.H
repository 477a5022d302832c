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
    Foam::stabilityMonitor

Description
    Keeps the state at the start of each step (positions, velocities,
    pressures: the last good state, which eq. (9) also reads) and stops a
    run that went unstable:
      - the time step fell below timeStep/minDeltaT (checked before the
        step);
      - the PPE failed in p/maxFailures consecutive steps;
      - a non-finite velocity after the corrector, or a non-finite pressure
        or position after the step;
      - a particle faster than timeStep/maxSpeed after the walls' put-back
        (the speed that sets the next step; a particle driven into a wall
        can be faster in the corrector and is put back);
      - the mechanical energy rose above timeStep/maxEnergyRise
        (energyWatch; the solver asks for the stop).
    The stop restores the state of the step's start, writes it as the time
    of that start, and exits with FatalError naming the cause, the entry
    to change and the last regular write (an instability that grew over
    several steps has already disturbed the state written).

SourceFiles
    stabilityMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef stabilityMonitor_H
#define stabilityMonitor_H

#include "particleSystem.H"
#include "isphTimeControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class stabilityMonitor Declaration
\*---------------------------------------------------------------------------*/

class stabilityMonitor
{
    // Private Data

        Time& runTime_;
        const isphTimeControl& timeControl_;

        // The state at the start of the step

            vectorField r0_;
            vectorField U0_;
            scalarField p0_;

        //- Time of the last regular write (the start, at first)
        mutable scalar lastWriteTime_;


public:

    // Constructors

        stabilityMonitor(Time& runTime, const isphTimeControl& timeControl);


    // Member Functions

        //- Keep the particles' state as the start of the step
        void keep(const particleSystem& particles);

        //- Positions and velocities at the start of the step
        const vectorField& r0() const
        {
            return r0_;
        }

        const vectorField& U0() const
        {
            return U0_;
        }

        //- Record a regular write at time t
        void written(const scalar t) const
        {
            lastWriteTime_ = t;
        }

        //- Before the step: stop if the time step has collapsed
        void checkDeltaT(particleSystem& particles);

        //- After the step: finite values and no runaway particle;
        //  UmaxCorrector is the corrector's largest speed
        void checkStep
        (
            const scalar UmaxCorrector,
            particleSystem& particles
        );

        //- Restore the state of the step's start, write it and stop
        void stop(const string& reason, particleSystem& particles);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
