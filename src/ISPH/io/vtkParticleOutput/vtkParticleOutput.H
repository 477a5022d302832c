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
    Foam::vtkParticleOutput

Description
    VTK output of the particles at every write time, for ParaView.

    Each call of write() (from isphSolver::writeObject, i.e. at the write
    times of the run) writes

        <case>/VTK/<cloud>_<timeIndex>.vtp

    as XML PolyData in appended raw binary (vtk::formatType::APPEND_BINARY,
    OpenFOAM's vtk::appendRawFormatter, with the DataArray format named
    "appended" as the VTK format specifies): one VERTS cell per particle,
    Points = the particle positions (x, 0, z), the time as "TimeValue"
    FieldData (as OpenFOAM's own writers do), and the PointData

        U (vector), p, speed = |U| (Float32), freeSurface, origId (Int32).

    The file series <case>/VTK/<cloud>.vtp.series (JSON, read by ParaView
    as one time-dependent data set) lists every file written so far and
    is rewritten after every write.  On a restarted run the entries of the
    existing series with a time below the start time are kept (the files
    of later times are no longer part of the series); without a .series
    file, the <cloud>_<index>.vtp files of VTK/ are scanned for the time in
    their header comment.

    With mirrors on, the mirror particles of the last step are written as
    well, to <case>/VTK/<cloud>Mirrors_<timeIndex>.vtp with the series
    <cloud>Mirrors.vtp.series: Points = mirror positions, PointData
    U, p (= mirrorParticles::p, source pressure plus offset), source (the
    fluid particle mirrored) and element (the wall element).

    Dictionary (the output sub-dictionary of system/isphSolution):

    \verbatim
    output
    {
        vtk         yes;    // write VTK/<cloud>_<index>.vtp (default yes)
        mirrors     no;     // also VTK/<cloud>Mirrors_<index>.vtp
                            // (default no)
    }
    \endverbatim

    With vtk on, the walls are written as well (writeWalls: the fixed walls
    and the bodies' faces where they are at the time), as line cells to
    <case>/VTK/walls_<timeIndex>.vtp with the series walls.vtp.series and
    the cell data "wall" (the index of the named wall, in the order of
    geometryDict, bodies last).

    Serial output only: each process writes its own particles to the VTK/
    folder of its case path.

SourceFiles
    vtkParticleOutput.C

\*---------------------------------------------------------------------------*/

#ifndef vtkParticleOutput_H
#define vtkParticleOutput_H

#include "particleSystem.H"
#include "mirrorParticles.H"
#include "wallGeometry.H"
#include "foamVtkSeriesWriter.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                      Class vtkParticleOutput Declaration
\*---------------------------------------------------------------------------*/

class vtkParticleOutput
{
    // Private Data

        const Time& runTime_;

        //- Cloud name: the stem of the file names
        word cloudName_;

        //- Write the particles
        Switch vtk_;

        //- Write the mirror particles
        Switch mirrors_;

        //- File series of the particles
        mutable vtk::seriesWriter series_;

        //- File series of the mirror particles
        mutable vtk::seriesWriter mirrorSeries_;

        //- File series of the walls
        mutable vtk::seriesWriter wallSeries_;

        //- True once the wall series of an earlier run has been read back
        mutable bool wallsRestarted_;

        //- True once the series of an earlier run have been read back
        mutable bool restarted_;


    // Private Member Functions

        //- The output folder <case>/VTK
        fileName outputDir() const;

        //- Stem of the files: cloud name, or cloud name plus "Mirrors"
        word stem(const bool mirrors) const;

        //- Read back the series of a previous run (entries with a time
        //  below the start time), from the .series file or else by
        //  scanning the VTK/<stem>_<index>.vtp files
        void restart(const word& stem, vtk::seriesWriter& series) const;

        //- Write the fluid particles to file
        void writeParticles
        (
            const fileName& file,
            const particleSystem& particles
        ) const;

        //- Write the mirror particles to file
        void writeMirrors
        (
            const fileName& file,
            const particleSystem& particles,
            const mirrorParticles& mirrors
        ) const;


public:

    // Constructors

        //- Construct for the cloud name and the output dictionary
        vtkParticleOutput
        (
            const Time& runTime,
            const word& cloudName,
            const dictionary& dict
        );

        //- No copy construct
        vtkParticleOutput(const vtkParticleOutput&) = delete;

        //- No copy assignment
        void operator=(const vtkParticleOutput&) = delete;


    // Member Functions

        //- True when the particles are written
        bool active() const
        {
            return vtk_;
        }

        //- Write the files of the current time and update the series
        void write
        (
            const particleSystem& particles,
            const mirrorParticles& mirrors
        ) const;

        //- Write the walls (fixed walls and the faces of the bodies where
        //  they are now) to VTK/walls_<index>.vtp, one line cell per
        //  segment with the cell data "wall" (index into walls.names()),
        //  and the series VTK/walls.vtp.series (with vtk on)
        void writeWalls(const wallGeometry& walls) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
