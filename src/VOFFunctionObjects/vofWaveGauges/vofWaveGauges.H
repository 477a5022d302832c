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
    Foam::functionObjects::vofWaveGauges

Group
    grpVOFFunctionObjects

Description
    Wave gauges of a VOF (interFoam, overInterDyMFoam) run: the free-surface
    elevation eta above the still water level at given positions x_g along
    a 2D flume (the x-z plane, z up), in the format of the ISPH solver's
    waveGauges, so that the two records are read and compared alike.

    Method.  The vertical line x = x_g (at the mid-plane of the mesh in y)
    is sampled from zMax down to zMin in steps of dz, the phase fraction
    interpolated cell-point-wise (interpolationCellPoint) in the cell that
    holds each sample.  The surface is the first (highest) sample with
    alpha >= threshold, refined by linear interpolation between that sample
    and the one above it (alpha_a < threshold <= alpha_b):

        z_s = z_b + (threshold - alpha_b)/(alpha_a - alpha_b) (z_a - z_b)
        eta = z_s - stillWaterLevel

    As in the ISPH gauges, under a breaking wave the topmost continuous
    water is taken, spray thinner than a cell counts where its alpha
    reaches the threshold, and a line with no water (or no cell) writes
    nan.  Water already at zMax gives eta = zMax - stillWaterLevel (the
    range clips it).  In parallel each sample comes from the processor
    that holds it.

    Written to

        postProcessing/<name>/<startTime>/surfaceElevation.dat

    with a header line "# x = x1 x2 ..." and the columns Time, eta1, eta2,
    ... (tab separated), one row per write.

    Without the phase-fraction field (a mesh utility) nothing is written.

    Limits: on an overset mesh a sample inside a hole (the body) reads the
    background's meaningless alpha: put the gauges where only one mesh is.

Usage
    \verbatim
    functions
    {
        gauges
        {
            type            vofWaveGauges;
            libs            (VOFFunctionObjects);
            x               (1.6 3.55 6.55);
            stillWaterLevel 0.38;
            zMin            0;          // default: the mesh's lowest z
            zMax            0.65;       // default: the mesh's highest z
            dz              1e-3;       // default: (zMax - zMin)/2000
            writeControl    adjustableRunTime;
            writeInterval   0.01;
        }
    }
    \endverbatim

    \table
        Property        | Description                     | Required | Default
        x               | gauge positions [m]             | yes      |
        stillWaterLevel | z of the still water [m]        | yes      |
        alpha           | phase-fraction field            | no       | alpha.water
        threshold       | alpha of the surface            | no       | 0.5
        zMin, zMax      | the sampled range [m]           | no       | mesh bounds
        dz              | sample spacing [m]              | no       | range/2000
    \endtable

SourceFiles
    vofWaveGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_vofWaveGauges_H
#define functionObjects_vofWaveGauges_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class vofWaveGauges Declaration
\*---------------------------------------------------------------------------*/

class vofWaveGauges
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Gauge positions
        scalarList x_;

        //- Still water level
        scalar stillWaterLevel_;

        //- Name of the phase-fraction field
        word alphaName_;

        //- Alpha of the surface
        scalar threshold_;

        //- Sampled range and spacing
        scalar zMin_;
        scalar zMax_;
        scalar dz_;

        //- The header is written
        bool writtenHeader_;


    // Private Member Functions

        //- Alpha at the samples of the line x = xg, from the top (-1 where
        //  no cell holds a sample)
        void sampleLine(const scalar xg, scalarList& alpha) const;

        //- Elevation from the samples of one line (nan: no water)
        scalar elevation(const scalarList& alpha) const;

        void writeFileHeader(Ostream& os);

        //- No copy construct
        vofWaveGauges(const vofWaveGauges&) = delete;

        //- No copy assignment
        void operator=(const vofWaveGauges&) = delete;


public:

    //- Runtime type information
    TypeName("vofWaveGauges");


    // Constructors

        vofWaveGauges
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~vofWaveGauges() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
