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
    Foam::functionObjects::overtopping

Group
    grpISPHFunctionObjects

Description
    Water over a dam: the volume that has crossed the crest line, counted
    per particle.  Every particle is on the reservoir side (x below the
    crest's x) or over the crest; the volume overtopped is the volume of
    the particles over the crest, plus those over it that have since left
    the domain through the sink behind the dam.  A particle is counted once
    however often it is seen, and one that falls back over the crest is
    taken off again.  Written to

        postProcessing/<name>/<startTime>/overtopping.dat

    with the columns time q V VL: discharge per metre of width since the
    last write [m2/s], cumulative volume per metre [m2], and the cumulative
    volume over the flume width [litres].

    At every write the log has the volume balance per metre: water on the
    reservoir side + overtopped + removed elsewhere (left the domain without
    crossing the crest) = the water at the start, which holds to the
    particle (a difference is reported).

    The crest line is the vertical x = crest.x() above crest.z(), given as
    'crest' or found from a wall ('wall'): the upstream end of its highest
    edge.

    Restart: the counts of the restart time (the water at the start, what
    had left the domain over the crest and elsewhere) are read from
    <time>/uniform/functionObjects/functionObjectProperties, written at
    every write time, so the volume and the balance carry on; a restart
    from a time without them warns and counts only the particles over the
    crest at that time.

Usage
    \verbatim
    functions
    {
        overtopping
        {
            type            overtopping;
            libs            (ISPHFunctionObjects);
            wall            dam;        // or: crest (7.8 0 0.45);
            width           1.195;      // flume width for VL [m]
            writeControl    adjustableRunTime;
            writeInterval   0.02;
        }
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        type        | overtopping                          | yes      |
        libs        | (ISPHFunctionObjects)                | yes      |
        wall        | wall whose crest is the line         | either   |
        crest       | a point of the crest line            | either   |
        width       | flume width for the litres [m]       | no       | 1
    \endtable

SourceFiles
    overtopping.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_overtopping_H
#define functionObjects_overtopping_H

#include "particleFunctionObject.H"
#include "writeFile.H"
#include "labelList.H"
#include "boolList.H"
#include "point.H"

namespace Foam
{
namespace functionObjects
{

class overtopping
:
    public particleFunctionObject,
    public writeFile
{
    // Private Data

        //- A point of the crest line (x: the line, z: its foot)
        point crest_;

        //- Flume width for the volume in litres
        scalar width_;

        //- Per original particle id: 0 reservoir side, 1 over the crest,
        //  -1 not seen (yet, or any more)
        labelList side_;

        //- Scratch: the ids seen in this step
        boolList seen_;

        //- Particles over the crest now / removed after crossing /
        //  removed elsewhere
        label nOver_;
        label nRemovedOver_;
        label nRemovedElsewhere_;

        //- Particles on the reservoir side now
        label nReservoir_;

        //- Particles at the start (or restart, with the sink's count)
        label nStart_;

        //- Volume at the last write and its time
        scalar Vlast_;
        scalar tLast_;


    // Private Member Functions

        //- The upstream end of the highest edge of the named wall
        point crestOfWall(const word& wallName, const dictionary& dict) const;

        //- Classify the particles now (updates the counts)
        void classify();

        //- Overtopped volume per metre
        scalar volume() const;


protected:

    virtual void writeFileHeader(Ostream& os);

    overtopping(const overtopping&) = delete;
    void operator=(const overtopping&) = delete;


public:

    TypeName("overtopping");

    overtopping(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~overtopping() = default;

    virtual bool read(const dictionary& dict);

    //- Count the crossings of this step (run every step)
    virtual bool execute();

    //- Write the record and the volume balance
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
