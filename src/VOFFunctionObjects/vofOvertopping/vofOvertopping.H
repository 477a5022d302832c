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
    Foam::functionObjects::vofOvertopping

Group
    grpVOFFunctionObjects

Description
    Water over a dam in a VOF run of a 2D flume (the x-z plane), in the
    format of the ISPH solver's overtopping.

    Overtopped volume.  The crest line is the vertical x = x_c above z_c
    ('crest').  The faces that carry it are the internal faces whose normal
    is along x, on the plane of such faces nearest x_c, with their centre
    above z_c (processor faces counted once).  Every time step adds

        V += dt sum_f alphaPhi_f / b

    with alphaPhi_f the face's water flux in +x (waterFlux: the MULES flux
    of the step, or phi times the upwind alpha) and b the mesh's thickness
    in y, so V is per metre of width.  Written to

        postProcessing/<name>/<startTime>/overtopping.dat

    with the columns time q V VL: discharge per metre since the last write
    [m2/s], cumulative volume per metre [m2], and the volume over the flume
    width [litres].

    Without a flux field (postProcess on a written time) a step adds
    nothing; without the phase fraction (a mesh utility) nothing is
    written.  Restart: V, the outflow and the starting volume are kept with the
    function object's state (uniform/functionObjects) and read back.

Usage
    \verbatim
    functions
    {
        overtopping
        {
            type            vofOvertopping;
            libs            (VOFFunctionObjects);
            crest           (7 0 0.42);   // x and z of the crest line
            width           1.195;        // flume width for VL [m]
            writeControl    adjustableRunTime;
            writeInterval   0.02;
        }
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        crest       | a point of the crest line            | yes      |
        width       | flume width for the litres [m]       | no       | 1
        alpha       | phase-fraction field                 | no       | alpha.water
        alphaPhi    | its flux field                       | no       | alphaPhi0.<phase>
        phi         | volumetric flux (fallback)           | no       | phi
    \endtable

SourceFiles
    vofOvertopping.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_vofOvertopping_H
#define functionObjects_vofOvertopping_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "labelList.H"
#include "point.H"
#include "waterFlux.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class vofOvertopping Declaration
\*---------------------------------------------------------------------------*/

class vofOvertopping
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- A point of the crest line (x: the line, z: its foot)
        point crest_;

        //- Flume width for the volume in litres
        scalar width_;

        //- The water flux
        waterFlux water_;

        //- Faces of the crest line: internal faces and owned processor
        //  faces, with the sign that makes their flux positive in +x
        labelList crestFaces_;
        List<scalar> crestSign_;

        //- x of the plane of faces used
        scalar xPlane_;

        //- Mesh thickness in y
        scalar thickness_;

        //- Volume over the crest per metre
        scalar V_;

        //- Time and V of the last write
        scalar tLast_;
        scalar VLast_;

        //- The header is written
        bool writtenHeader_;


    // Private Member Functions

        //- Find the faces of the crest line
        void findCrestFaces();

        void writeFileHeader(Ostream& os);

        //- No copy construct
        vofOvertopping(const vofOvertopping&) = delete;

        //- No copy assignment
        void operator=(const vofOvertopping&) = delete;


public:

    //- Runtime type information
    TypeName("vofOvertopping");


    // Constructors

        vofOvertopping
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~vofOvertopping() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Add this step's flux over the crest
        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
