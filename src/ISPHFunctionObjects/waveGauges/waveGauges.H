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
    Foam::functionObjects::waveGauges

Group
    grpISPHFunctionObjects

Description
    Wave gauges: the free-surface elevation eta above the still water level
    at given positions x_g along the tank (the x-z plane, z up), like the
    resistance or ultrasonic gauges of a wave flume.

    Method.  At each gauge the vertical line x = x_g is scanned from the top
    of the scan range down, in steps of d0/4 (the last sample on zMin), and
    at each sample z the kernel-interpolated fluid fraction

        C(z) = sum_j V_j W(|r_j - (x_g, 0, z)|)

    is evaluated over the particles (V_j = d0^2, the particle volume; W the
    solver's kernel, system/isphSchemes).  C is about 1 inside the water, 0
    in the air and close to 0.5 on a flat surface (half of the support is
    filled), as alpha = 0.5 of a VOF solution.  The surface is the first
    (highest) sample with C >= threshold, refined by linear interpolation
    of C between that sample and the one above it:

        z_s = z_b + (threshold - C_b)/(C_a - C_b) (z_a - z_b)
        eta = z_s - stillWaterLevel

    Only particles within the kernel support of the line matter: they are
    collected once per gauge and write (|x_j - x_g| < support) and sorted by
    z, so that each sample sums over the particles within the support only.

    Consequences of the method:
    - Isolated droplets and spray do not count: a lone particle gives at
      most C = V W(0) (0.27 for the cubic B-spline with h = 1.3 d0), below
      the default threshold 0.5; nor does a thin sheet of one particle.
    - Under a breaking wave (air below water) the topmost continuous water
      is taken, i.e. the overturning jet when it passes over the gauge.
    - Mirror (wall) particles are not included: within a kernel support
      (2.6 d0 for the default kernel) of a wall C is deficient and eta is
      biased low; place the gauges away from the walls.

    Conventions:
    - No water at the gauge (no particle within the support of the line, or
      C < threshold on the whole scan range): eta is written as nan (numpy's
      loadtxt reads it as NaN; test with numpy.isnan).
    - Water above the top of the scan range (only with an explicit zMax:
      C >= threshold already at zMax): eta = zMax - stillWaterLevel, i.e.
      clipped to the range.
    - Default scan range: from the highest to the lowest z of the particles
      within the support of the gauge line, each widened by the kernel
      support (so that the scan starts where C = 0); set zMin/zMax to
      ignore e.g. a landslide block or high spray.

    The values are written to the log and to

        postProcessing/<name>/<startTime>/surfaceElevation.dat

    with a header line "# x = x1 x2 ..." naming the gauge positions and the
    columns Time, eta1, eta2, ... (one per gauge, in the order of x,
    tab separated), one row per write.

Usage
    Example of function object specification in system/controlDict:
    \verbatim
    functions
    {
        gauges
        {
            type            waveGauges;
            libs            (ISPHFunctionObjects);

            x               (4 8 12);   // gauge positions
            stillWaterLevel 1.0;        // z of the still water surface

            // Optional entries
            zMin            0.5;        // default: lowest particle - support
            zMax            2.0;        // default: highest particle + support
            threshold       0.5;        // fluid fraction of the surface
            writeControl    timeStep;
            writeInterval   1;
            log             true;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                          | Required | Default
        type         | type name: waveGauges                | yes      |
        libs         | library: ISPHFunctionObjects         | yes      |
        x            | x of the gauges (list)               | yes      |
        stillWaterLevel | z of the still water surface      | yes      |
        zMin         | bottom of the scan range             | no | lowest particle z - support
        zMax         | top of the scan range                | no | highest particle z + support
        threshold    | fluid fraction C of the surface, in (0, 1) | no | 0.5
        log          | write the values to the log as well  | no       | true
        writeToFile  | write the values to surfaceElevation.dat | no   | true
        writePrecision | digits of the values in the file   | no       | writePrecision
        writeControl | when to write (timeControl)          | no       | timeStep
        writeInterval | steps or time between writes        | no       | 1
    \endtable

    The defaults of zMin and zMax are found per gauge and per write, from
    the particles within the support of the gauge line.

See also
    Foam::functionObjects::particleFunctionObject
    Foam::functionObjects::writeFile
    Foam::SPHKernel

SourceFiles
    waveGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_waveGauges_H
#define functionObjects_waveGauges_H

#include "particleFunctionObject.H"
#include "writeFile.H"
#include "scalarList.H"

#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class waveGauges Declaration
\*---------------------------------------------------------------------------*/

class waveGauges
:
    public particleFunctionObject,
    public writeFile
{
protected:

    // Protected Data

        //- x of the gauges
        scalarList x_;

        //- z of the still water surface
        scalar stillWaterLevel_;

        //- Bottom of the scan range (when set)
        scalar zMin_;

        //- Top of the scan range (when set)
        scalar zMax_;

        //- Whether zMin, zMax were given
        bool hasZMin_;
        bool hasZMax_;

        //- Fluid fraction of the surface
        scalar threshold_;

        //- Scratch: (z, (x - x_g)^2) of the particles near one gauge,
        //- sorted by z
        mutable std::vector<std::pair<scalar, scalar>> strip_;


    // Protected Member Functions

        //- Fluid fraction C at height z on the line of the strip
        scalar fraction(const scalar z) const;

        //- Surface elevation eta at gauge x (nan: no water)
        scalar elevation(const scalar xg) const;

        //- File header information (once)
        virtual void writeFileHeader(Ostream& os);


        //- No copy construct
        waveGauges(const waveGauges&) = delete;

        //- No copy assignment
        void operator=(const waveGauges&) = delete;


public:

    //- Runtime type information
    TypeName("waveGauges");


    // Constructors

        //- Construct from Time and dictionary
        waveGauges
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~waveGauges() = default;


    // Member Functions

        //- Read x, stillWaterLevel, zMin, zMax, threshold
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
