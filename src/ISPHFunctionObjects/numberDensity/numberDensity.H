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
    Foam::functionObjects::numberDensity

Group
    grpISPHFunctionObjects

Description
    Number density of the fluid particles of isphLandslideFoam in a box,
        n_i = sum_j V W(|r_i - r_j|)    (j over the fluid particles, i
                                         included, V = d0^2)
    with the solver's kernel (isphSolver::kernel()) at the positions of the
    end of the step.  Wall mirrors are not counted: choose a box whose
    particles have complete supports (at least one support radius from
    walls and the free surface), where n = 1 for undisturbed water.

    Writes to the log and to
        postProcessing/<name>/<startTime>/numberDensity.dat
    the columns (tab separated, '#' header lines)
    - Time
    - nParticles: fluid particles in the box
    - mean, min, max: of n_i over those particles (0 when there are none)

Usage
    \verbatim
    deepWater
    {
        type            numberDensity;
        libs            (ISPHFunctionObjects);
        box             ((0.5 0 0.09) (6.5 0 0.25));   // x-z bounds
        writeControl    writeTime;
    }
    \endverbatim

    \table
        Property     | Description                          | Required | Default
        type         | type name: numberDensity             | yes      |
        libs         | library: ISPHFunctionObjects         | yes      |
        box          | (min max) corners of the region      | yes      |
        log          | write the values to the log as well  | no       | true
        writeControl | when to write (timeControl)          | no       | timeStep
    \endtable

See also
    Foam::functionObjects::particleFunctionObject
    Foam::SPHKernel
    Foam::cellList

SourceFiles
    numberDensity.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_numberDensity_H
#define functionObjects_numberDensity_H

#include "particleFunctionObject.H"
#include "writeFile.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class numberDensity Declaration
\*---------------------------------------------------------------------------*/

class numberDensity
:
    public particleFunctionObject,
    public writeFile
{
    // Private Data

        //- The region (x and z bounds are used)
        boundBox box_;


    // Private Member Functions

        //- File header information (once)
        virtual void writeFileHeader(Ostream& os);

        //- No copy construct
        numberDensity(const numberDensity&) = delete;

        //- No copy assignment
        void operator=(const numberDensity&) = delete;


public:

    //- Runtime type information
    TypeName("numberDensity");


    // Constructors

        //- Construct from Time and dictionary
        numberDensity
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~numberDensity() = default;


    // Member Functions

        //- Read the box and the controls
        virtual bool read(const dictionary& dict);

        //- Execute, does nothing
        virtual bool execute();

        //- Evaluate and write
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
