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
    Foam::functionObjects::bodyState

Group
    grpISPHFunctionObjects

Description
    Motion of a rigid body (a landslide) and the fluid force on it, written
    to the log and to

        postProcessing/<name>/<startTime>/bodyState.dat

    with the columns time s U a Fx Fz x z: displacement along the direction
    of motion, its rate and acceleration, the fluid force per unit width,
    and the position of the body's reference point (its centroid).

Usage
    \verbatim
    functions
    {
        slide
        {
            type            bodyState;
            libs            (ISPHFunctionObjects);
            body            wedge;      // default: the first body
        }
    }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        type        | bodyState                          | yes      |
        libs        | (ISPHFunctionObjects)              | yes      |
        body        | name of the body in geometryDict   | no       | first body
    \endtable

SourceFiles
    bodyState.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bodyState_H
#define functionObjects_bodyState_H

#include "particleFunctionObject.H"
#include "writeFile.H"

namespace Foam
{
namespace functionObjects
{

class bodyState
:
    public particleFunctionObject,
    public writeFile
{
    // Private Data

        //- Index of the body
        label bodyI_;


protected:

    virtual void writeFileHeader(Ostream& os);

    bodyState(const bodyState&) = delete;
    void operator=(const bodyState&) = delete;


public:

    TypeName("bodyState");

    bodyState(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~bodyState() = default;

    virtual bool read(const dictionary& dict);

    virtual bool execute();

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
