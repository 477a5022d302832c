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
    Foam::functionObjects::surgeFront

Group
    grpISPHFunctionObjects

Description
    Position of the surge front of a dam break along the bed, in the
    dimensionless form of Martin & Moyce (1952), for the collapse of a water
    column of width a standing against a wall.

    With up = -g/|g|, the height of a particle above the bed is
    (r - origin) & up and its distance from the wall along the bed is
    (r - origin) & direction.  The front is the edge of the water ahead of
    the furthest particle within the bed layer (a particle stands for the
    square of side d0 around it):

        xFront = max (r - origin) & direction + d0/2
                 over the particles with (r - origin) & up < bedLayer

    (0 when no particle is in the layer), and

        T = t sqrt(2 |g|/a),    Z = xFront/a

    (Martin & Moyce's T = n t sqrt(g/a) for their n^2 = 2 column of height
    2a; Z = 1 at T = 0 for a column filled on the lattice, as the front of
    a VOF run read where alpha = 1/2).  They are written to the log and to the file

        postProcessing/<name>/<startTime>/surgeFront.dat

    with the columns Time, xFront, T, Z.  On a restart the file is opened in
    the directory of the new start time (a new name with the time appended
    when that file exists already, see writeFile); T uses the absolute
    time, so a restarted series continues the first one.

Usage
    Example of function object specification in system/controlDict:
    \verbatim
    functions
    {
        front
        {
            type            surgeFront;
            libs            (ISPHFunctionObjects);

            origin          (0 0 0);    // foot of the wall, on the bed
            direction       (1 0 0);    // along the bed, into the tank
            a               0.057;      // column width

            // Optional entries
            bedLayer        0.002;      // default 2 d0
            writeControl    timeStep;
            writeInterval   1;
            log             true;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                          | Required | Default
        type         | type name: surgeFront                | yes      |
        libs         | library: ISPHFunctionObjects         | yes      |
        origin       | foot of the wall the column stood against, at bed level | yes |
        direction    | along the bed from the wall into the tank (normalised) | yes |
        a            | width of the water column            | yes      |
        bedLayer     | height above the bed of the particles that count | no | 2 d0
        log          | write the values to the log as well  | no       | true
        writeToFile  | write the values to surgeFront.dat   | no       | true
        writePrecision | digits of the values in the file   | no       | writePrecision
        writeControl | when to write (timeControl)          | no       | timeStep
        writeInterval | steps or time between writes        | no       | 1
    \endtable

    The direction may point either way, e.g. (-1 0 0) for a mirrored case;
    it should be normal to g (a component along g is removed, with a
    warning).

See also
    Foam::functionObjects::particleFunctionObject
    Foam::functionObjects::writeFile
    Foam::functionObjects::timeControl

SourceFiles
    surgeFront.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_surgeFront_H
#define functionObjects_surgeFront_H

#include "particleFunctionObject.H"
#include "writeFile.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class surgeFront Declaration
\*---------------------------------------------------------------------------*/

class surgeFront
:
    public particleFunctionObject,
    public writeFile
{
protected:

    // Protected Data

        //- Foot of the wall, on the bed
        point origin_;

        //- Unit vector along the bed, from the wall into the tank
        vector direction_;

        //- Unit vector opposite to gravity
        vector up_;

        //- Column width
        scalar a_;

        //- Height above the bed of the particles that count
        scalar bedLayer_;


    // Protected Member Functions

        //- Front position xFront at the current state
        scalar front() const;

        //- File header information (once)
        virtual void writeFileHeader(Ostream& os);


        //- No copy construct
        surgeFront(const surgeFront&) = delete;

        //- No copy assignment
        void operator=(const surgeFront&) = delete;


public:

    //- Runtime type information
    TypeName("surgeFront");


    // Constructors

        //- Construct from Time and dictionary
        surgeFront
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~surgeFront() = default;


    // Member Functions

        //- Read origin, direction, a, bedLayer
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
