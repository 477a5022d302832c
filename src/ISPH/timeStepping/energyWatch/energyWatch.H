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
    Foam::energyWatch

Description
    Watches the mechanical energy of the water and the bodies, which the
    method must not raise: gravity and the pressure exchange energy between
    them, viscosity, the slide's friction, its stop on the buffer and the
    sinks take it away, and only a body of prescribed motion puts work in.
    After each step

        E     = sum_i m (|U_i|^2/2 - g & r_i)
              + sum_b M_b (U_b^2/2 - g & x_b)        (coupled bodies b)
        W    += -sum_b (F_b & e_b) U_b dt            (other bodies: the work
                                                      they do on the water)
        rise  = (E - W) - min over the run so far of (E - W)
        scale = max(largest kinetic energy so far, M |g| d0)

    with F_b the fluid force on body b, e_b its direction of motion, M the
    water's mass and M |g| d0 the potential energy of lifting all of it by
    one particle spacing (still water rearranging its lattice exchanges
    less).  A rise above maxEnergyRise times the scale is energy the
    method made: the stability monitor stops the run.  A slide that
    started on the water's surface with shifting off (tests/stability/
    energyMade) makes energy with no particle reaching maxSpeed and stops
    at 0.514 of the scale; the other runs of the test suite rise by at
    most 0.072 (verification/lightSlide), the rest by less than 0.02.

    \verbatim
    timeStep                    // system/isphSolution
    {
        maxEnergyRise   0.5;    // a larger rise stops the run (0: off,
                                // nothing computed)
    }
    \endverbatim

    Limits: the sums run in a fixed order (fixedOrderSum), so the watch,
    like the run, does not depend on the thread count.  The work of a
    prescribed body is its pressure force times its velocity at the end of
    the step (first order in dt).  A restarted run watches from its start
    time.

SourceFiles
    energyWatch.C

\*---------------------------------------------------------------------------*/

#ifndef energyWatch_H
#define energyWatch_H

#include "particleSystem.H"
#include "rigidBodies.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class energyWatch Declaration
\*---------------------------------------------------------------------------*/

class energyWatch
{
    // Private Data

        //- A rise above maxRise_ times the scale stops the run (0: off)
        const scalar maxRise_;

        //- Steps watched
        label nSteps_;

        //- Work the non-coupled bodies did on the water [J/m]
        scalar workIn_;

        //- Lowest E - W so far
        scalar minNet_;

        //- Largest kinetic energy so far
        scalar maxKinetic_;

        //- M |g| d0 of the first step watched
        scalar floor_;

        //- The last step's rise and scale
        scalar rise_;
        scalar scale_;

        //- Largest rise/scale of the run, and its time
        scalar largestFraction_;
        scalar largestTime_;


public:

    // Constructors

        //- From the timeStep dictionary of system/isphSolution
        explicit energyWatch(const dictionary& dict);


    // Member Functions

        //- Kinetic and potential energy of the particles [J/m]
        static void particleEnergy
        (
            const particleSystem& particles,
            const vector& g,
            scalar& kinetic,
            scalar& potential
        );

        //- After the step from t - dt to t
        void update
        (
            const particleSystem& particles,
            const rigidBodies& bodies,
            const vector& g,
            const scalar t,
            const scalar dt
        );

        //- Whether the last step rose above maxEnergyRise
        bool exceeded() const
        {
            return maxRise_ > 0 && fraction() > maxRise_;
        }

        //- The last step's rise over the scale (0 while the scale is 0:
        //  no gravity and no motion)
        scalar fraction() const
        {
            return scale_ > VSMALL ? rise_/scale_ : 0;
        }

        //- What went wrong, for the stability monitor's stop
        string reason() const;

        //- One line for the end of the log
        void print(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
