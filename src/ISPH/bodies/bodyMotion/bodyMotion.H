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
    Foam::bodyMotion

Description
    Motion of a rigid body along one direction (a landslide on its incline),
    selected at run time in the body's "motion" dictionary:

    \verbatim
    motion
    {
        type        coupledSlide;   // fixed | prescribed | coupledSlide
        direction   (1 0 -1);       // along the incline, downwards;
                                    // default (1 0 0), normalised, its
                                    // y component dropped
        ...                         // the model's entries
    }
    \endverbatim

    The state is the displacement s along the direction, its rate U and
    acceleration a.  A model advances the state over one step given the
    fluid force as an affine function of the body's acceleration,
    F(a) = F0 + K (a - a0): the pressure is linear in the acceleration of
    the walls (Neumann condition), so two PPE solves give F0 and K and the
    coupled equation is solved exactly (no added-mass instability).

SourceFiles
    bodyMotion.C

\*---------------------------------------------------------------------------*/

#ifndef bodyMotion_H
#define bodyMotion_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class bodyMotion Declaration
\*---------------------------------------------------------------------------*/

class bodyMotion
{
public:

    //- State along the direction of motion
    struct state
    {
        scalar s = 0;
        scalar U = 0;
        scalar a = 0;
        bool stopped = false;
    };

    //- Fluid force as an affine function of the acceleration a
    struct fluidForce
    {
        vector F0 = Zero;   //!< force for a = a0
        vector K = Zero;    //!< dF/da
        scalar a0 = 0;

        vector operator()(const scalar a) const
        {
            return F0 + (a - a0)*K;
        }
    };


protected:

    // Protected Data

        //- Unit direction of motion
        vector direction_;


public:

    //- Runtime type information
    TypeName("bodyMotion");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            bodyMotion,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit bodyMotion(const dictionary& dict);

        //- No copy construct
        bodyMotion(const bodyMotion&) = delete;

        //- No copy assignment
        void operator=(const bodyMotion&) = delete;


    // Selectors

        static autoPtr<bodyMotion> New(const dictionary& dict);


    //- Destructor
    virtual ~bodyMotion() = default;


    // Member Functions

        const vector& direction() const
        {
            return direction_;
        }

        //- True when the motion depends on the fluid force
        virtual bool coupled() const = 0;

        //- The acceleration to assume in the PPE for the step from t to
        //  t + dt (exact for a prescribed motion, the last one otherwise)
        virtual scalar predictAcceleration
        (
            const state& st,
            const scalar t,
            const scalar dt
        ) const = 0;

        //- Advance the state from t to t + dt for the body's mass per unit
        //  width, gravity and fluid force
        virtual void advance
        (
            state& st,
            const scalar t,
            const scalar dt,
            const scalar mass,
            const vector& g,
            const fluidForce& F
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
