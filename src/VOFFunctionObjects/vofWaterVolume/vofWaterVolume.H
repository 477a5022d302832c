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
    Foam::functionObjects::vofWaterVolume

Group
    grpVOFFunctionObjects

Description
    The water balance of a VOF run of a 2D flume (x-z plane, one cell
    thick): the water in the domain, sum_c alpha_c V_c / b, plus what has
    left through the boundary since the start (the outward water flux of
    the non-coupled patches, waterFlux, integrated every time step) is the
    water at the start.  At every write the log has the balance and its
    change in per cent of the start, and

        postProcessing/<name>/<startTime>/waterVolume.dat

    the columns time domain out total change, per metre of width [m2] (b
    the mesh's thickness; change in %).  A loss that is not a flux through
    the boundary (a non-conservative interpolation, a phase fraction
    clipped) shows as a change.

    Restart: the outflow and the starting volume are kept with the function
    object's state (uniform/functionObjects) and read back.  Without the
    phase fraction (a mesh utility) nothing is written; without a flux
    (postProcess on a written time) a step adds nothing.

Usage
    \verbatim
    functions
    {
        water
        {
            type            vofWaterVolume;
            libs            (VOFFunctionObjects);
            writeControl    adjustableRunTime;
            writeInterval   0.1;
        }
    }
    \endverbatim

    \table
        Property    | Description                  | Required | Default
        alpha       | phase-fraction field         | no       | alpha.water
        alphaPhi    | its flux field               | no       | alphaPhi0.<phase>
        phi         | volumetric flux (fallback)   | no       | phi
    \endtable

SourceFiles
    vofWaterVolume.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_vofWaterVolume_H
#define functionObjects_vofWaterVolume_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "waterFlux.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class vofWaterVolume Declaration
\*---------------------------------------------------------------------------*/

class vofWaterVolume
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        waterFlux water_;

        //- Mesh thickness in y
        scalar thickness_;

        //- Out of the domain since the start, per metre
        scalar Vout_;

        //- Water in the domain at the start, per metre (< 0: not yet)
        scalar V0_;

        bool writtenHeader_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);

        //- No copy construct
        vofWaterVolume(const vofWaterVolume&) = delete;

        //- No copy assignment
        void operator=(const vofWaterVolume&) = delete;


public:

    //- Runtime type information
    TypeName("vofWaterVolume");


    // Constructors

        vofWaterVolume
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~vofWaterVolume() = default;


    // Member Functions

        //- Add this step's outflow
        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
