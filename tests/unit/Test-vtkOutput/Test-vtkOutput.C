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
Application
    Test-vtkOutput

Description
    Unit test of vtkParticleOutput.  In a temporary case (a minimal
    system/controlDict written by the test) a few particles, and the mirror
    particles of a flat bed, are written at three times; each .vtp is read
    back by parsing its XML and decoding the appended raw binary (Points,
    TimeValue, Verts and every point-data array, compared exactly with the
    float/int values written), and the .vtp.series files are checked.
    Then two restarts: from a start time with the .series file present
    (entries at and after the start time dropped), and without it (series
    rebuilt from the time='...' of the file headers, the Mirrors files not
    taken for the particles).  The switches (vtk no, mirrors default no)
    are checked as well.

    Prints one line "PASS: ..." or "FAIL: ..." per check; exit status 0 when
    all pass, 1 otherwise.

\*---------------------------------------------------------------------------*/

#include "Time.H"
#include "OSspecific.H"
#include "IStringStream.H"
#include "particleSystem.H"
#include "mirrorParticles.H"
#include "wallGeometry.H"
#include "vtkParticleOutput.H"
#include "isphTestTools.H"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace Foam;
using namespace Foam::isphTest;

// * * * * * * * * * * * * * * * * VTP reader  * * * * * * * * * * * * * * * //

//- One DataArray of an appended .vtp
struct dataArray
{
    std::string section;    // FieldData, Points, Verts or PointData
    std::map<std::string, std::string> attr;
    std::string bytes;      // decoded payload (after the UInt64 size)
    bool decoded = false;
};


//- A .vtp file in XML appended raw format, parsed
struct vtpFile
{
    bool ok = false;
    std::string error;
    std::string xml;                    // everything before AppendedData
    std::string encoding;
    std::map<std::string, std::string> vtkFile;   // VTKFile attributes
    std::map<std::string, std::string> piece;     // Piece attributes
    std::vector<dataArray> arrays;
    bool closed = false;                // ends with </VTKFile>

    const dataArray* find
    (
        const std::string& section,
        const std::string& name
    ) const
    {
        for (const dataArray& a : arrays)
        {
            if (a.section == section && a.attr.count("Name"))
            {
                if (a.attr.at("Name") == name)
                {
                    return &a;
                }
            }
        }
        return nullptr;
    }

    std::vector<std::string> names(const std::string& section) const
    {
        std::vector<std::string> list;
        for (const dataArray& a : arrays)
        {
            if (a.section == section && a.attr.count("Name"))
            {
                list.push_back(a.attr.at("Name"));
            }
        }
        return list;
    }
};


static std::map<std::string, std::string> attributes(const std::string& tag)
{
    std::map<std::string, std::string> attr;
    static const std::regex re("([A-Za-z_]+)=(['\"])([^'\"]*)\\2");
    for
    (
        std::sregex_iterator it(tag.begin(), tag.end(), re), end;
        it != end;
        ++it
    )
    {
        attr[(*it)[1].str()] = (*it)[3].str();
    }
    return attr;
}


static vtpFile readVtp(const std::string& file)
{
    vtpFile vtp;

    std::ifstream is(file, std::ios::in | std::ios::binary);
    if (!is)
    {
        vtp.error = "cannot open " + file;
        return vtp;
    }
    std::ostringstream buf;
    buf << is.rdbuf();
    const std::string content(buf.str());

    const auto app = content.find("<AppendedData");
    if (app == std::string::npos)
    {
        vtp.error = "no AppendedData";
        return vtp;
    }
    const auto appEnd = content.find('>', app);
    const auto underscore = content.find('_', appEnd);
    if (appEnd == std::string::npos || underscore == std::string::npos)
    {
        vtp.error = "bad AppendedData tag";
        return vtp;
    }
    vtp.encoding =
        attributes(content.substr(app, appEnd - app))["encoding"];
    const std::size_t base = underscore + 1;

    vtp.xml = content.substr(0, app);

    const auto tail = content.rfind("</VTKFile>");
    vtp.closed =
    (
        tail != std::string::npos
     && content.find_first_not_of(" \t\r\n", tail + 10) == std::string::npos
    );

    // Elements of the XML part, in order
    static const std::regex tagRe("<(/?)([A-Za-z]+)([^>]*)>");
    std::string section;
    for
    (
        std::sregex_iterator it(vtp.xml.begin(), vtp.xml.end(), tagRe), end;
        it != end;
        ++it
    )
    {
        const bool closing = !(*it)[1].str().empty();
        const std::string name((*it)[2].str());
        const std::string attrs((*it)[3].str());

        if (name == "VTKFile" && !closing)
        {
            vtp.vtkFile = attributes(attrs);
        }
        else if (name == "Piece" && !closing)
        {
            vtp.piece = attributes(attrs);
        }
        else if
        (
            name == "FieldData" || name == "Points"
         || name == "Verts" || name == "PointData" || name == "CellData"
        )
        {
            section = closing ? "" : name;
        }
        else if (name == "DataArray" && !closing)
        {
            dataArray a;
            a.section = section;
            a.attr = attributes(attrs);

            if (a.attr.count("offset"))
            {
                const std::size_t pos =
                    base + std::stoull(a.attr["offset"]);
                if (pos + sizeof(uint64_t) <= content.size())
                {
                    uint64_t nBytes = 0;
                    std::memcpy(&nBytes, &content[pos], sizeof(uint64_t));
                    if (pos + sizeof(uint64_t) + nBytes <= content.size())
                    {
                        a.bytes =
                            content.substr(pos + sizeof(uint64_t), nBytes);
                        a.decoded = true;
                    }
                }
            }
            vtp.arrays.push_back(a);
        }
    }

    vtp.ok = true;
    return vtp;
}


template<class T>
static std::vector<T> values(const dataArray* a)
{
    std::vector<T> v;
    if (a && a->decoded && a->bytes.size() % sizeof(T) == 0)
    {
        v.resize(a->bytes.size()/sizeof(T));
        if (!v.empty())
        {
            std::memcpy(v.data(), a->bytes.data(), a->bytes.size());
        }
    }
    return v;
}


static std::string attr
(
    const dataArray* a,
    const std::string& key
)
{
    if (a && a->attr.count(key))
    {
        return a->attr.at(key);
    }
    return "";
}


//- Attribute of a map, empty when absent
static std::string value
(
    const std::map<std::string, std::string>& attr,
    const std::string& key
)
{
    const auto iter = attr.find(key);
    return iter == attr.end() ? std::string() : iter->second;
}


//- Float32 array equal to the float of each component of fld
template<class Type>
static bool equalFloat(const dataArray* a, const UList<Type>& fld)
{
    const direction nCmpt = pTraits<Type>::nComponents;
    if (attr(a, "type") != "Float32") return false;
    const std::string nc(attr(a, "NumberOfComponents"));
    if ((nCmpt > 1 ? std::to_string(nCmpt) : std::string()) != nc)
    {
        return false;
    }

    const std::vector<float> v(values<float>(a));
    if (label(v.size()) != nCmpt*fld.size()) return false;

    forAll(fld, i)
    {
        for (direction d = 0; d < nCmpt; ++d)
        {
            const float expected =
                float(component(fld[i], d));
            if (v[nCmpt*i + d] != expected) return false;
        }
    }
    return true;
}


//- Int32 array equal to fld
static bool equalInt(const dataArray* a, const labelUList& fld)
{
    if (attr(a, "type") != "Int32") return false;
    const std::vector<int32_t> v(values<int32_t>(a));
    if (label(v.size()) != fld.size()) return false;
    forAll(fld, i)
    {
        if (v[i] != fld[i]) return false;
    }
    return true;
}


//- Checks common to every file: format, NumberOfPoints, Verts, TimeValue
static void checkLayout
(
    const vtpFile& vtp,
    const std::string& tag,
    const label n,
    const scalar timeValue
)
{
    check
    (
        value(vtp.vtkFile, "type") == "PolyData"
     && value(vtp.vtkFile, "byte_order") == "LittleEndian"
     && value(vtp.vtkFile, "header_type") == "UInt64"
     && vtp.encoding == "raw" && vtp.closed,
        tag + ": VTKFile PolyData, UInt64 headers, AppendedData raw, "
        "file ends with </VTKFile>"
    );

    bool allAppended = !vtp.arrays.empty();
    for (const dataArray& a : vtp.arrays)
    {
        allAppended =
            allAppended && a.decoded
         && a.attr.count("format") && a.attr.at("format") == "appended";
    }
    check
    (
        allAppended,
        tag + ": every DataArray format='appended' with a valid offset"
    );

    const std::string nStr(std::to_string(n));
    check
    (
        vtp.piece.count("NumberOfPoints")
     && vtp.piece.at("NumberOfPoints") == nStr
     && vtp.piece.count("NumberOfVerts")
     && vtp.piece.at("NumberOfVerts") == nStr,
        tag + ": NumberOfPoints = NumberOfVerts = " + nStr
    );

    const dataArray* tv = vtp.find("FieldData", "TimeValue");
    const std::vector<float> t(values<float>(tv));
    check
    (
        tv && attr(tv, "type") == "Float32"
     && attr(tv, "NumberOfTuples") == "1"
     && t.size() == 1 && t[0] == float(timeValue),
        tag + ": FieldData TimeValue = " + std::to_string(timeValue)
    );

    const dataArray* conn = vtp.find("Verts", "connectivity");
    const dataArray* offs = vtp.find("Verts", "offsets");
    check
    (
        equalInt(conn, identity(n)) && equalInt(offs, identity(n, 1)),
        tag + ": Verts connectivity 0..n-1, offsets 1..n"
    );
}


// * * * * * * * * * * * * * * * Series reader  * * * * * * * * * * * * * * * //

typedef std::vector<std::pair<std::string, double>> seriesList;

static seriesList readSeries(const std::string& file, bool& ok)
{
    seriesList list;
    std::ifstream is(file);
    ok = bool(is);
    if (!ok) return list;

    std::ostringstream buf;
    buf << is.rdbuf();
    const std::string s(buf.str());

    ok =
        s.find("\"file-series-version\"") != std::string::npos
     && s.find("\"files\"") != std::string::npos;

    static const std::regex re
    (
        "\\{\\s*\"name\"\\s*:\\s*\"([^\"]*)\"\\s*,"
        "\\s*\"time\"\\s*:\\s*([-+0-9.eE]+)\\s*\\}"
    );
    for
    (
        std::sregex_iterator it(s.begin(), s.end(), re), end;
        it != end;
        ++it
    )
    {
        list.emplace_back((*it)[1].str(), std::stod((*it)[2].str()));
    }
    return list;
}


static bool sameSeries(const seriesList& a, const seriesList& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if
        (
            a[i].first != b[i].first
         || std::abs(a[i].second - b[i].second)
          > 1e-12*std::max(1.0, std::abs(b[i].second))
        )
        {
            return false;
        }
    }
    return true;
}


static std::string str(const seriesList& a)
{
    std::string s("(");
    for (const auto& e : a)
    {
        s += " " + e.first + "@" + std::to_string(e.second);
    }
    return s + " )";
}


static void checkSeries
(
    const fileName& file,
    const seriesList& expected,
    const std::string& what
)
{
    bool ok = false;
    const seriesList got(readSeries(file, ok));
    check
    (
        ok && sameSeries(got, expected),
        file.name() + " " + what + ": " + str(got)
      + (sameSeries(got, expected) ? "" : " expected " + str(expected))
    );
}


// * * * * * * * * * * * * * * * * Test case * * * * * * * * * * * * * * * * //

//- Time on the test case, started at startTime
static autoPtr<Time> startAt(const tempCase& tc, const scalar startTime)
{
    dictionary entries;
    entries.add("startTime", startTime);
    entries.add("deltaT", scalar(0.05));
    entries.add("writePrecision", label(10));
    return tc.makeTime(entries);
}


//- Output dictionary with the given switches (none: defaults)
static dictionary outputDict(const word& vtk, const word& mirrors)
{
    dictionary dict;
    if (!vtk.empty()) dict.add("vtk", vtk);
    if (!mirrors.empty()) dict.add("mirrors", mirrors);
    return dict;
}


//- The particles of the test, with velocities and pressures for step k
static void setParticles(particleSystem& particles, const label k)
{
    const List<point> pts
    ({
        point(0.0123456789, 0, 0.0050000001),
        point(0.0234567891, 0, 0.0123456789),
        point(0.1, 0, 0.0075),
        point(0.3333333333, 0, 0.02),
        point(0.5, 0, 0.0999999),
        point(0.7071067812, 0, 0.0141421356)
    });

    particles.reset(pts);

    vectorField& U = particles.U();
    scalarField& p = particles.p();
    labelList& fs = particles.freeSurface();
    forAll(U, i)
    {
        U[i] = vector(0.1*i + 0.01*k + 1e-3/3, 0, -0.2*i + 0.0123);
        p[i] = 1000*9.81*(0.1 - pts[i].z()) + 0.123456789*(k + 1) + i;
        fs[i] = (i % 3 == 1) ? 1 : 0;
    }
}


//- Check the particle file against the particles
static void checkParticleFile
(
    const fileName& file,
    const particleSystem& particles,
    const scalar timeValue
)
{
    const std::string tag(file.name());
    const vtpFile vtp(readVtp(file));

    if (!check(vtp.ok, tag + ": written and parsed" + vtp.error))
    {
        return;
    }

    checkLayout(vtp, tag, particles.size(), timeValue);

    const std::vector<std::string> names(vtp.names("PointData"));
    check
    (
        names
     == std::vector<std::string>{"U", "p", "freeSurface", "origId", "speed"},
        tag + ": PointData arrays U p freeSurface origId speed"
    );

    check
    (
        equalFloat(vtp.find("Points", "Points"), particles.position()),
        tag + ": Points (Float32 x 3) equal the positions"
    );
    check
    (
        equalFloat(vtp.find("PointData", "p"), particles.p()),
        tag + ": p (Float32) equals the pressures"
    );
    check
    (
        equalFloat(vtp.find("PointData", "U"), particles.U()),
        tag + ": U (Float32 x 3) equals the velocities"
    );
    check
    (
        equalFloat(vtp.find("PointData", "speed"), mag(particles.U())()),
        tag + ": speed (Float32) equals |U|"
    );
    check
    (
        equalInt(vtp.find("PointData", "freeSurface"), particles.freeSurface())
     && equalInt(vtp.find("PointData", "origId"), particles.origId()),
        tag + ": freeSurface and origId (Int32) equal the flags and ids"
    );
}


//- Check the mirror file against the mirrors
static void checkMirrorFile
(
    const fileName& file,
    const particleSystem& particles,
    const mirrorParticles& mirrors,
    const scalar timeValue
)
{
    const std::string tag(file.name());
    const vtpFile vtp(readVtp(file));

    if (!check(vtp.ok, tag + ": written and parsed" + vtp.error))
    {
        return;
    }

    checkLayout(vtp, tag, mirrors.size(), timeValue);

    check
    (
        vtp.names("PointData")
     == std::vector<std::string>{"U", "p", "source", "element"},
        tag + ": PointData arrays U p source element"
    );

    scalarField p(mirrors.size());
    forAll(p, m)
    {
        p[m] = mirrors.p(m, particles.p());
    }

    check
    (
        equalFloat(vtp.find("Points", "Points"), mirrors.position())
     && equalFloat(vtp.find("PointData", "U"), mirrors.U()),
        tag + ": Points and U equal the mirror positions and velocities"
    );
    check
    (
        equalFloat(vtp.find("PointData", "p"), p),
        tag + ": p equals mirrors.p(m, p) (source pressure plus offset)"
    );
    check
    (
        equalInt(vtp.find("PointData", "source"), mirrors.source())
     && equalInt(vtp.find("PointData", "element"), mirrors.element()),
        tag + ": source and element (Int32) equal the mirror addressing"
    );
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    const tempCase tc("Test-vtkOutput");
    const fileName vtkDir(tc.caseDir()/"VTK");

    const scalar d0 = 0.01;
    const scalar rho = 1000;

    // Wall for the mirrors: a flat bed z = 0, fluid above
    IStringStream wallsIs
    (
        "bed { points ((-1 0 0) (2 0 0)); condition noSlip; }"
    );
    const dictionary wallsDict(wallsIs);
    const wallGeometry walls(wallsDict);

    // Run 1: write at (t, index) = (0, 0), (0.25, 5), (0.5, 10)
    {
        autoPtr<Time> runTimePtr(startAt(tc, 0));
        Time& runTime = runTimePtr();

        particleSystem particles(runTime, "particles", d0, rho);
        setParticles(particles, 0);

        const mirrorParticles noMirrors;
        vtkParticleOutput out
        (
            runTime, particles.name(), outputDict("yes", "yes")
        );
        vtkParticleOutput defaults
        (
            runTime, "defaults", outputDict("", "")
        );
        vtkParticleOutput off
        (
            runTime, "off", outputDict("no", "")
        );

        check(out.active() && defaults.active() && !off.active(),
            "vtk switch: yes, default yes, no");

        // t = 0: particles, empty mirrors
        out.write(particles, noMirrors);
        checkParticleFile(vtkDir/"particles_0.vtp", particles, 0);
        checkMirrorFile
        (
            vtkDir/"particlesMirrors_0.vtp", particles, noMirrors, 0
        );

        // t = 0.25
        runTime.setTime(0.25, 5);
        setParticles(particles, 5);
        out.write(particles, noMirrors);
        checkParticleFile(vtkDir/"particles_5.vtp", particles, 0.25);

        // t = 0.5, mirrors of the bed
        runTime.setTime(0.5, 10);
        setParticles(particles, 10);
        mirrorParticles mirrors;
        mirrors.generate
        (
            walls,
            particles.position(),
            particles.U(),
            vector(0, 0, -9.81),
            rho,
            3*d0
        );
        check(mirrors.size() > 0,
            "mirrors of the bed: " + std::to_string(mirrors.size()));

        out.write(particles, mirrors);
        defaults.write(particles, mirrors);
        off.write(particles, mirrors);

        checkParticleFile(vtkDir/"particles_10.vtp", particles, 0.5);
        checkMirrorFile
        (
            vtkDir/"particlesMirrors_10.vtp", particles, mirrors, 0.5
        );

        checkSeries
        (
            vtkDir/"particles.vtp.series",
            {{"particles_0.vtp", 0}, {"particles_5.vtp", 0.25},
             {"particles_10.vtp", 0.5}},
            "lists the three writes"
        );
        checkSeries
        (
            vtkDir/"particlesMirrors.vtp.series",
            {{"particlesMirrors_0.vtp", 0}, {"particlesMirrors_5.vtp", 0.25},
             {"particlesMirrors_10.vtp", 0.5}},
            "lists the three writes"
        );

        // Defaults: particles only; off: nothing
        checkParticleFile(vtkDir/"defaults_10.vtp", particles, 0.5);
        checkSeries
        (
            vtkDir/"defaults.vtp.series",
            {{"defaults_10.vtp", 0.5}},
            "(defaults) lists its write"
        );
        check
        (
            !exists(vtkDir/"defaultsMirrors_10.vtp")
         && !exists(vtkDir/"defaultsMirrors.vtp.series"),
            "mirrors default no: no defaultsMirrors files"
        );
        check
        (
            !exists(vtkDir/"off_10.vtp") && !exists(vtkDir/"off.vtp.series")
         && !exists(vtkDir/"offMirrors_10.vtp"),
            "vtk no: no off files"
        );
    }

    // Run 2: restart from 0.25 with the .series files present
    {
        autoPtr<Time> runTimePtr(startAt(tc, 0.25));
        Time& runTime = runTimePtr();
        check(runTime.startTime().value() == 0.25,
            "restart: start time 0.25");

        particleSystem particles(runTime, "particles", d0, rho);
        setParticles(particles, 7);

        const mirrorParticles noMirrors;
        vtkParticleOutput out
        (
            runTime, particles.name(), outputDict("yes", "yes")
        );

        runTime.setTime(0.25, 5);
        out.write(particles, noMirrors);

        checkParticleFile(vtkDir/"particles_5.vtp", particles, 0.25);
        checkSeries
        (
            vtkDir/"particles.vtp.series",
            {{"particles_0.vtp", 0}, {"particles_5.vtp", 0.25}},
            "after restart at 0.25 keeps t < 0.25, appends the new write"
        );
        checkSeries
        (
            vtkDir/"particlesMirrors.vtp.series",
            {{"particlesMirrors_0.vtp", 0}, {"particlesMirrors_5.vtp", 0.25}},
            "after restart at 0.25 keeps t < 0.25, appends the new write"
        );
    }

    // Run 3: restart from 0.5 without particles.vtp.series: scan the files
    {
        rm(vtkDir/"particles.vtp.series");

        autoPtr<Time> runTimePtr(startAt(tc, 0.5));
        Time& runTime = runTimePtr();

        particleSystem particles(runTime, "particles", d0, rho);
        setParticles(particles, 15);

        const mirrorParticles noMirrors;
        vtkParticleOutput out
        (
            runTime, particles.name(), outputDict("yes", "no")
        );

        runTime.setTime(0.75, 15);
        out.write(particles, noMirrors);

        checkParticleFile(vtkDir/"particles_15.vtp", particles, 0.75);
        checkSeries
        (
            vtkDir/"particles.vtp.series",
            {{"particles_0.vtp", 0}, {"particles_5.vtp", 0.25},
             {"particles_15.vtp", 0.75}},
            "rebuilt by scanning (t < 0.5, no Mirrors files), plus new write"
        );
    }

    return summary(tc);
}


// ************************************************************************* //
