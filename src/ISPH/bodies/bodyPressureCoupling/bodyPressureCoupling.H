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
    Foam::bodyPressureCoupling

Description
    The bodies stage: the motion of each body, eq. (16) for a coupled
    slide, solved together with the PPE, and the move of the bodies' walls.

    The pressure depends on the bodies' accelerations through the Neumann
    condition of their walls (the mirror pressure offsets
    rho (g - a_wall).(r_mirror - r_fluid)), and the PPE is linear in them:

        F(a) = F0 + K (a - a0),    p(a) = p0 + (a - a0)/delta (p1 - p0)

    with p0, F0 the pressure and fluid force for the accelerations a0 that
    each body's motion predicts, and p1, F1 = F0 + K delta those of a second
    solve with a coupled body's acceleration raised by delta = 0.1 |g|
    (1 m/s2 without gravity).  The coupled equation of motion
    m a = F_gravity + F(a) + friction is then solved exactly for a
    (bodyMotion::advance): stable for light slides, where an explicit
    force lags the added mass.  A stopped slide needs no second solve.

    The blend of p0 and p1 is exact for one coupled body; a case with more
    than one is refused.  Bodies of prescribed or fixed motion are not
    limited: their accelerations enter the Neumann condition as given.

SourceFiles
    bodyPressureCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef bodyPressureCoupling_H
#define bodyPressureCoupling_H

#include "rigidBodies.H"
#include "mirrorParticles.H"
#include "cellList.H"
#include "SPHKernel.H"
#include "DynamicField.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class bodyPressureCoupling Declaration
\*---------------------------------------------------------------------------*/

class bodyPressureCoupling
{
    // Private Data

        rigidBodies& bodies_;

        const vector g_;
        const scalar rho_;

        //- Trial change of a coupled body's acceleration
        const scalar delta_;

        // Scratch, sized once

            //- Predicted accelerations
            List<scalar> a0_;

            //- Fluid force for a0 and its derivative
            List<vector> F0_;
            List<vector> K_;

            //- Pressure of the first solve
            scalarField p0_;

            DynamicField<scalar> pMirror_;


    // Private Member Functions

        //- Fluid force on every body for the fluid pressures p
        void forces
        (
            const wallGeometry& walls,
            const cellList& cells,
            const mirrorParticles& mirrors,
            const SPHKernel& kernel,
            const scalar d0,
            const UList<vector>& rFluid,
            const UList<scalar>& p,
            List<vector>& F
        );


public:

    //- Solves the PPE for the walls' current accelerations and writes the
    //  pressure into the particles; false when it failed for good
    typedef std::function<bool()> ppeSolve;


    // Constructors

        //- Construct for the bodies of constant/geometryDict (its bodies
        //  dictionary names the error of a second coupled body), gravity
        //  and density
        bodyPressureCoupling
        (
            rigidBodies& bodies,
            const dictionary& bodiesDict,
            const vector& g,
            const scalar rho
        );


    // Member Functions

        //- True when the case has bodies (otherwise the stage is skipped)
        bool active() const
        {
            return bodies_.size() > 0;
        }

        //- Before the PPE: the walls take the accelerations that the
        //  bodies' motions predict for the step from t to t + dt
        void predict
        (
            const scalar t,
            const scalar dt,
            wallGeometry& walls,
            mirrorParticles& mirrors,
            const UList<vector>& rFluid
        );

        //- After the first solve (p holds its pressure): advance each
        //  body's motion with the fluid force, re-solving once with trial
        //  accelerations for a coupled body, and leave in p the pressure for
        //  the accelerations found.  False when a solve failed for good.
        bool couple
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
        );

        //- At the end of the step: stop the bodies that reached their stop
        //  and move their walls; t is the time at the step's start
        void move(const scalar t, wallGeometry& walls);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
