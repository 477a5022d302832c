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
#include "foamVtkAppendRawFormatter.H"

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


//- OpenFOAM's appended raw formatter (vtk::formatType::APPEND_BINARY),
//  naming the DataArray format "appended" as the VTK file format
//  specifies (OpenFOAM writes "append": VTK itself only looks for the
//  offset attribute, stricter readers such as meshio want "appended")
class appendedRawFormatter
:
    public vtk::appendRawFormatter
{
public:

    explicit appendedRawFormatter(std::ostream& os)
    :
        vtk::appendRawFormatter(os)
    {}

    virtual const char* name() const
    {
        return "appended";
    }
};


/*---------------------------------------------------------------------------*\
                     Class appendedPolyData Declaration
\*---------------------------------------------------------------------------*/

//- A .vtp file of vertices in XML appended (raw binary) format, written
//  with OpenFOAM's vtk::formatter.  The XML part is written as the arrays
//  are declared (each DataArray with its offset into the AppendedData);
//  close() then writes the AppendedData, the payload of each array in the
//  order of declaration.  Arrays are referenced, not copied: they must be
//  alive until close().
class appendedPolyData
{
    // Private Data

        std::ofstream os_;

        autoPtr<vtk::formatter> format_;

        //- Number of points (and of vertex cells)
        const label nPoints_;

        //- Writers of the AppendedData, in order of declaration
        std::vector<std::function<void(vtk::formatter&)>> data_;

        //- In the PointData section
        bool inPointData_;


    // Private Member Functions

        vtk::formatter& format()
        {
            return *format_;
        }

        //- Declare a data array of n values of Type; the payload comes later
        template<class Type>
        void declare(const word& name, const UList<Type>& fld)
        {
            typedef typename pTraits<Type>::cmptType cmptType;
            constexpr direction nCmpt = pTraits<Type>::nComponents;

            static_assert
            (
                std::is_same<label, cmptType>::value
             || std::is_floating_point<cmptType>::value,
                "Label and floating-point vector space only"
            );

            uint64_t payLoad = 0;
            if (std::is_same<label, cmptType>::value)
            {
                payLoad = vtk::sizeofData<label, nCmpt>(fld.size());
                format().beginDataArray<label, nCmpt>(name, payLoad);
            }
            else
            {
                payLoad = vtk::sizeofData<float, nCmpt>(fld.size());
                format().beginDataArray<float, nCmpt>(name, payLoad);
            }
            format().endDataArray();

            const UList<Type>* fldPtr = &fld;
            data_.push_back
            (
                [payLoad, fldPtr](vtk::formatter& fmt)
                {
                    fmt.writeSize(payLoad);
                    vtk::writeList(fmt, *fldPtr);
                }
            );
        }


public:

    // Constructors

        //- Open the file and write the header, the TimeValue, the points
        //  and one vertex cell per point
        appendedPolyData
        (
            const fileName& file,
            const std::string& comment,
            const scalar timeValue,
            const UList<vector>& points
        )
        :
            os_(),
            format_(),
            nPoints_(points.size()),
            data_(),
            inPointData_(false)
        {
            mkDir(file.path());
            os_.open(file, std::ios::out | std::ios::binary);

            if (!os_.good())
            {
                FatalErrorInFunction
                    << "Cannot open " << file << " for writing"
                    << exit(FatalError);
            }

            format_.reset(new appendedRawFormatter(os_));

            format()
                .xmlHeader()
                .xmlComment(comment)
                .beginVTKFile<vtk::fileTag::POLY_DATA>();

            // FieldData: TimeValue (one tuple, as vtk::formatter writes it
            // inline, here with its payload appended)
            {
                const uint64_t payLoad = vtk::sizeofData<float>(1);

                format().beginFieldData();
                format().beginDataArray<float, 1, 1>("TimeValue", payLoad);
                format().endDataArray();
                format().endFieldData();

                data_.push_back
                (
                    [payLoad, timeValue](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        fmt.write(timeValue);
                    }
                );
            }

            format().tag
            (
                vtk::fileTag::PIECE,
                vtk::fileAttr::NUMBER_OF_POINTS, nPoints_,
                vtk::fileAttr::NUMBER_OF_VERTS, nPoints_
            );

            // Points
            {
                const uint64_t payLoad = vtk::sizeofData<float, 3>(nPoints_);

                format().tag(vtk::fileTag::POINTS);
                format().beginDataArray<float, 3>
                (
                    vtk::dataArrayAttr::POINTS,
                    payLoad
                );
                format().endDataArray();
                format().endTag(vtk::fileTag::POINTS);

                const UList<vector>* ptsPtr = &points;
                data_.push_back
                (
                    [payLoad, ptsPtr](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        vtk::writeList(fmt, *ptsPtr);
                    }
                );
            }

            // Verts: point i is cell i (connectivity i, offsets i+1)
            {
                const uint64_t payLoad = vtk::sizeofData<label>(nPoints_);
                const label n = nPoints_;

                format().tag(vtk::fileTag::VERTS);

                format().beginDataArray<label>
                (
                    vtk::dataArrayAttr::CONNECTIVITY,
                    payLoad
                );
                format().endDataArray();
                data_.push_back
                (
                    [payLoad, n](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        vtk::writeIdentity(fmt, n);
                    }
                );

                format().beginDataArray<label>
                (
                    vtk::dataArrayAttr::OFFSETS,
                    payLoad
                );
                format().endDataArray();
                data_.push_back
                (
                    [payLoad, n](vtk::formatter& fmt)
                    {
                        fmt.writeSize(payLoad);
                        vtk::writeIdentity(fmt, n, 1);
                    }
                );

                format().endTag(vtk::fileTag::VERTS);
            }
        }


    //- Destructor: finish the file if close() was not called
    ~appendedPolyData()
    {
        close();
    }


    // Member Functions

        //- Declare a point data array (one value per point)
        template<class Type>
        void pointData(const word& name, const UList<Type>& fld)
        {
            if (fld.size() != nPoints_)
            {
                FatalErrorInFunction
                    << "Field " << name << " has " << fld.size()
                    << " values for " << nPoints_ << " points"
                    << abort(FatalError);
            }

            if (!inPointData_)
            {
                format().beginPointData();
                inPointData_ = true;
            }

            declare(name, fld);
        }

        //- Write the XML end and the AppendedData, close the file
        void close()
        {
            if (!format_)
            {
                return;
            }

            if (inPointData_)
            {
                format().endPointData();
                inPointData_ = false;
            }

            format().endPiece();
            format().endTag(vtk::fileTag::POLY_DATA);

            format().beginAppendedData();
            for (const auto& writer : data_)
            {
                writer(format());
            }
            format().endAppendedData();

            format().endVTKFile();

            format_.clear();
            data_.clear();
            os_.close();
        }
};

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

    appendedPolyData vtp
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

    appendedPolyData vtp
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
