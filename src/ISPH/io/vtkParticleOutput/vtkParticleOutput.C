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
\*---------------------------------------------------------------------------*/

#include "vtkParticleOutput.H"
#include "Time.H"
#include "OSspecific.H"
#include "foamVtkOutput.H"
#include "foamVtkOutputOptions.H"
#include "appendedPolyData.H"

#include <fstream>
#include <functional>
#include <type_traits>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- Same test as vtk::seriesWriter: value below upper, with a tolerance
inline bool lessThan(const scalar val, const scalar upper)
{
    return (val < upper && mag(val - upper) > ROOTVSMALL);
}


} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::vtkParticleOutput::outputDir() const
{
    return runTime_.path()/"VTK";
}


Foam::word Foam::vtkParticleOutput::stem(const bool mirrors) const
{
    return mirrors ? word(cloudName_ + "Mirrors") : cloudName_;
}


void Foam::vtkParticleOutput::restart
(
    const word& stem,
    vtk::seriesWriter& series
) const
{
    series.clear();

    const fileName dir(outputDir());
    const scalar startTime = runTime_.startTime().value();
    const fileName seriesFile(dir/(stem + ".vtp.series"));

    if (isFile(seriesFile))
    {
        // Entries of files still on disk with a time below the start time
        series.load(dir/(stem + ".vtp"), true, startTime);
        return;
    }

    if (!isDir(dir))
    {
        return;
    }

    // No series file: scan VTK/<stem>_<digits>.vtp for the time='...' of the
    // header comment (strict names: "particles" must not take the files of
    // "particlesMirrors")
    const std::string prefix(stem + "_");

    for (const fileName& file : readDir(dir, fileName::FILE))
    {
        if
        (
            !file.hasExt("vtp")
         || file.size() <= prefix.size() + 4
         || file.compare(0, prefix.size(), prefix) != 0
        )
        {
            continue;
        }

        const std::string index
        (
            file.substr(prefix.size(), file.size() - prefix.size() - 4)
        );
        if (index.find_first_not_of("0123456789") != std::string::npos)
        {
            continue;
        }

        std::ifstream is(dir/file);
        std::string header(1024, '\0');
        is.read(&header.front(), header.size());
        header.resize(is.gcount());

        auto beg = header.find("time='");
        if (beg == std::string::npos)
        {
            continue;
        }
        beg += 6;
        const auto end = header.find('\'', beg);

        scalar timeValue = 0;
        if
        (
            end != std::string::npos
         && readScalar(header.substr(beg, end - beg), timeValue)
         && lessThan(timeValue, startTime)
        )
        {
            series.append(timeValue, file);
        }
    }

    series.sort();
}


void Foam::vtkParticleOutput::writeParticles
(
    const fileName& file,
    const particleSystem& particles
) const
{
    const vectorField& U = particles.U();

    scalarField speed(U.size());
    forAll(U, i)
    {
        speed[i] = mag(U[i]);
    }

    vtk::appendedPolyData vtp
    (
        file,
        "case='" + runTime_.globalCaseName()
      + "' cloud='" + particles.name()
      + "' time='" + runTime_.timeName()
      + "' index='" + Foam::name(runTime_.timeIndex())
      + "'",
        runTime_.value(),
        particles.position()
    );

    vtp.pointData("U", U);
    vtp.pointData("p", particles.p());
    vtp.pointData("freeSurface", particles.freeSurface());
    vtp.pointData("origId", particles.origId());
    vtp.pointData("speed", speed);

    vtp.close();
}


void Foam::vtkParticleOutput::writeMirrors
(
    const fileName& file,
    const particleSystem& particles,
    const mirrorParticles& mirrors
) const
{
    const scalarField& pFluid = particles.p();

    scalarField p(mirrors.size());
    forAll(p, m)
    {
        p[m] = mirrors.p(m, pFluid);
    }

    vtk::appendedPolyData vtp
    (
        file,
        "case='" + runTime_.globalCaseName()
      + "' cloud='" + stem(true)
      + "' time='" + runTime_.timeName()
      + "' index='" + Foam::name(runTime_.timeIndex())
      + "'",
        runTime_.value(),
        mirrors.position()
    );

    vtp.pointData("U", mirrors.U());
    vtp.pointData("p", p);
    vtp.pointData("source", mirrors.source());
    vtp.pointData("element", mirrors.element());

    vtp.close();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vtkParticleOutput::vtkParticleOutput
(
    const Time& runTime,
    const word& cloudName,
    const dictionary& dict
)
:
    runTime_(runTime),
    cloudName_(cloudName),
    vtk_(dict.getOrDefault<Switch>("vtk", true)),
    mirrors_(dict.getOrDefault<Switch>("mirrors", false)),
    series_(),
    mirrorSeries_(),
    wallSeries_(),
    wallsRestarted_(false),
    restarted_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::vtkParticleOutput::write
(
    const particleSystem& particles,
    const mirrorParticles& mirrors
) const
{
    if (!vtk_ && !mirrors_)
    {
        return;
    }

    // First write of this run: take over the series of an earlier run
    if (!restarted_)
    {
        if (vtk_)
        {
            restart(stem(false), series_);
        }
        if (mirrors_)
        {
            restart(stem(true), mirrorSeries_);
        }
        restarted_ = true;
    }

    const fileName dir(outputDir());
    const word index(Foam::name(runTime_.timeIndex()));

    if (vtk_)
    {
        const word name(stem(false));
        const fileName file(dir/(name + "_" + index + ".vtp"));

        writeParticles(file, particles);

        series_.append(runTime_.value(), file.name());
        series_.write(dir/(name + ".vtp"));
    }

    if (mirrors_)
    {
        const word name(stem(true));
        const fileName file(dir/(name + "_" + index + ".vtp"));

        writeMirrors(file, particles, mirrors);

        mirrorSeries_.append(runTime_.value(), file.name());
        mirrorSeries_.write(dir/(name + ".vtp"));
    }
}


void Foam::vtkParticleOutput::writeWalls(const wallGeometry& walls) const
{
    if (!vtk_)
    {
        return;
    }

    const word name("walls");
    if (!wallsRestarted_)
    {
        restart(name, wallSeries_);
        wallsRestarted_ = true;
    }

    const fileName dir(outputDir());
    const fileName file
    (
        dir/(name + "_" + Foam::name(runTime_.timeIndex()) + ".vtp")
    );
    mkDir(dir);

    // A few dozen segments: ASCII XML
    const UList<wallGeometry::segment>& segs = walls.segments();
    const label n = segs.size();

    std::ofstream os(file);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << " for writing" << exit(FatalError);
    }
    os.precision(9);
    os  << "<?xml version='1.0'?>\n"
        << "<!-- case='" << runTime_.globalCaseName() << "' cloud='" << name
        << "' time='" << runTime_.timeName() << "' index='"
        << runTime_.timeIndex() << "' -->\n"
        << "<VTKFile type='PolyData' version='1.0' byte_order='LittleEndian'"
        << " header_type='UInt64'>\n<PolyData>\n"
        << "<FieldData><DataArray type='Float32' Name='TimeValue'"
        << " NumberOfTuples='1' format='ascii'>" << runTime_.value()
        << "</DataArray></FieldData>\n"
        << "<Piece NumberOfPoints='" << 2*n << "' NumberOfLines='" << n
        << "'>\n<Points><DataArray type='Float32' NumberOfComponents='3'"
        << " format='ascii'>\n";
    for (const wallGeometry::segment& s : segs)
    {
        os  << s.start.x() << ' ' << s.start.y() << ' ' << s.start.z() << ' '
            << s.end.x() << ' ' << s.end.y() << ' ' << s.end.z() << '\n';
    }
    os  << "</DataArray></Points>\n<Lines>\n"
        << "<DataArray type='Int64' Name='connectivity' format='ascii'>\n";
    for (label i = 0; i < 2*n; ++i)
    {
        os  << i << ((i % 20 == 19) ? '\n' : ' ');
    }
    os  << "\n</DataArray>\n"
        << "<DataArray type='Int64' Name='offsets' format='ascii'>\n";
    for (label i = 0; i < n; ++i)
    {
        os  << 2*(i + 1) << ((i % 20 == 19) ? '\n' : ' ');
    }
    os  << "\n</DataArray>\n</Lines>\n<CellData>\n"
        << "<DataArray type='Int32' Name='wall' format='ascii'>\n";
    for (const wallGeometry::segment& s : segs)
    {
        os  << s.wall << ' ';
    }
    os  << "\n</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n"
        << "</VTKFile>\n";
    os.close();

    wallSeries_.append(runTime_.value(), file.name());
    wallSeries_.write(dir/(name + ".vtp"));
}


// ************************************************************************* //
