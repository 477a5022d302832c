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
    Foam::functionObjects::particleFunctionObject

Group
    grpISPHFunctionObjects

Description
    Base class for function objects that work on the particles of
    isphLandslideFoam.

    There is no mesh, and hence no "region0" objectRegistry for
    regionFunctionObject: the solver registers itself in the Time registry
    as "isphSolver" (before the time loop, so before the function objects
    start), and this class keeps a reference to it.  Derived classes reach
    the particles (particleSystem: position, U, p, freeSurface, mass, d0...)
    through particles() and the gravity, step statistics and time control
    through solver().

    Function objects are read at the first Time::run() and executed after
    every step, so solver().stats() always describes the step just taken.

    A function object that accumulates (a count, a volume) keeps it over a
    restart with the state functions of stateFunctionObject (setProperty /
    getProperty): written at every write time to
    <time>/uniform/functionObjects/functionObjectProperties.

Usage
    The entries common to every function object (type, libs, log and the
    executeControl/writeControl entries of timeControl) only:
    \verbatim
    someParticleFunction
    {
        type        <particle function object type>;
        libs        (ISPHFunctionObjects);
        log         true;
    }
    \endverbatim

    \table
        Property     | Description                          | Required | Default
        type         | type name                            | yes      |
        libs         | library with the type: ISPHFunctionObjects | yes |
        log          | write to the log (Info) as well      | no       | true
    \endtable

See also
    Foam::functionObjects::stateFunctionObject
    Foam::isphSolver
    Foam::particleSystem

SourceFiles
    particleFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleFunctionObject_H
#define functionObjects_particleFunctionObject_H

#include "stateFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class isphSolver;
class particleSystem;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                   Class particleFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class particleFunctionObject
:
    public stateFunctionObject
{
protected:

    // Protected Data

        //- The solver, registered in Time as "isphSolver"
        const isphSolver& solver_;


    // Protected Member Functions

        //- Look up the solver in Time, failing with a clear message when
        //- the function object is not run by isphLandslideFoam
        static const isphSolver& lookupSolver
        (
            const word& name,
            const Time& runTime
        );


        //- No copy construct
        particleFunctionObject(const particleFunctionObject&) = delete;

        //- No copy assignment
        void operator=(const particleFunctionObject&) = delete;


public:

    //- Runtime type information
    TypeName("particleFunctionObject");


    // Constructors

        //- Construct from Time and dictionary
        particleFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleFunctionObject() = default;


    // Member Functions

        // Access

            //- The solver (gravity, rho, stats(), timeControl()...)
            const isphSolver& solver() const
            {
                return solver_;
            }

            //- The fluid particles
            const particleSystem& particles() const;


        //- Read the common controls (log)
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
