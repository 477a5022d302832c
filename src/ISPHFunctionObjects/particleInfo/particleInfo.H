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
    Foam::functionObjects::particleInfo

Group
    grpISPHFunctionObjects

Description
    Writes the state of the particles of isphLandslideFoam after each step,
    to the log and to the file

        postProcessing/<name>/<startTime>/particleInfo.dat

    with the columns (tab separated, '#' header lines):
    - Time
    - nParticles: number of fluid particles
    - nFreeSurface: free-surface particles of the step (Dirichlet
      pressure, freeSurfaceDetector)
    - nMirror: mirror (wall) particles of the step
    - kineticEnergy: sum of 0.5 m |U|^2 over the particles [J/m]
    - potentialEnergy: sum of m (-g & r) over the particles [J/m], zero at
      the origin of the coordinates
    - ppeIterations: iterations of the pressure solve of the step
    - ppeResidual: final residual of the pressure solve of the step
    - Umax: largest particle speed after the corrector [m/s]
    - xUmax, zUmax: where the fastest particle is at the end of the step
      (where an instability starts)

    The energies are per unit width (2D, m = rho d0^2); their sum is the
    mechanical energy, whose decay measures the dissipation.

    On a restart the file is opened in the directory of the new start time;
    when that file exists already, a new one with the time appended to its
    name is created (writeFile).

Usage
    Example of function object specification in system/controlDict:
    \verbatim
    functions
    {
        particleInfo1
        {
            type            particleInfo;
            libs            (ISPHFunctionObjects);

            // Optional entries
            writeControl    timeStep;
            writeInterval   1;
            log             true;
            writeToFile     true;
            writePrecision  8;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                          | Required | Default
        type         | type name: particleInfo              | yes      |
        libs         | library: ISPHFunctionObjects         | yes      |
        log          | write the values to the log as well  | no       | true
        writeToFile  | write the values to particleInfo.dat | no       | true
        writePrecision | digits of the values in the file   | no       | writePrecision
        writeControl | when to write (timeControl)          | no       | timeStep
        writeInterval | steps or time between writes        | no       | 1
    \endtable

See also
    Foam::functionObjects::particleFunctionObject
    Foam::functionObjects::writeFile
    Foam::functionObjects::timeControl
    Foam::functionObjects::cloudInfo

SourceFiles
    particleInfo.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleInfo_H
#define functionObjects_particleInfo_H

#include "particleFunctionObject.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class particleInfo Declaration
\*---------------------------------------------------------------------------*/

class particleInfo
:
    public particleFunctionObject,
    public writeFile
{
protected:

    // Protected Member Functions

        //- File header information (once)
        virtual void writeFileHeader(Ostream& os);


        //- No copy construct
        particleInfo(const particleInfo&) = delete;

        //- No copy assignment
        void operator=(const particleInfo&) = delete;


public:

    //- Runtime type information
    TypeName("particleInfo");


    // Constructors

        //- Construct from Time and dictionary
        particleInfo
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleInfo() = default;


    // Member Functions

        //- Read the controls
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
