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
    Test-lagrangianIO

Description
    Unit test of particleSystem: its lagrangian fields, reorder() and
    remove().  In a temporary case (a minimal system/controlDict written by
    the test) a cloud of 300 particles with given positions, velocities,
    pressures, free-surface flags (and, after a permutation, origIds) is
    written by Time::writeNow():
    - in binary: <case>/<time>/lagrangian/<cloud>/{position,U,p,
      freeSurface,origId} exist, and a particleSystem constructed at that
      time (same Time after setTime, and a new Time started there) reads
      every field back bitwise;
    - in ascii with writePrecision 17: read back within 1e-15 relative,
      and bitwise (17 digits round-trip a double);
    - fields of different sizes at a time are a FatalError;
    - a cloud at a time without files is empty (found() false);
    - reorder(newToOld) permutes all five fields consistently;
    - remove(drop) drops exactly the flagged particles, keeping the order;
    - reset() puts particles at rest with p = 0, flags 0, origId 0..n-1;
      mass() = rho d0^2, volume() = d0^2.

    Prints one line "PASS: ..." or "FAIL: ..." per check; exit status 0 when
    all pass, 1 otherwise.

\*---------------------------------------------------------------------------*/

#include "Time.H"
#include "OSspecific.H"
#include "particleSystem.H"
#include "IFstream.H"
#include "isphTestTools.H"

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace Foam;
using namespace Foam::isphTest;

// * * * * * * * * * * * * * * * * Comparisons * * * * * * * * * * * * * * * //

template<class T>
static bool bitwise(const UList<T>& a, const UList<T>& b)
{
    return a.size() == b.size()
        && (a.empty() || std::memcmp(a.cdata(), b.cdata(), a.byteSize()) == 0);
}


static scalar relErr(const UList<scalar>& a, const UList<scalar>& b)
{
    if (a.size() != b.size()) return GREAT;
    scalar e = 0;
    forAll(a, i)
    {
        e = max(e, std::abs(a[i] - b[i])/max(std::abs(b[i]), VSMALL));
    }
    return e;
}


static scalar relErr(const UList<vector>& a, const UList<vector>& b)
{
    if (a.size() != b.size()) return GREAT;
    scalar e = 0;
    forAll(a, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            const scalar bd = b[i][d];
            const scalar diff = std::abs(a[i][d] - bd);
            e = max(e, (bd == 0) ? (diff == 0 ? 0 : GREAT) : diff/std::abs(bd));
        }
    }
    return e;
}


//- A copy of all fields of a cloud
struct snapshot
{
    vectorField position;
    vectorField U;
    scalarField p;
    labelList freeSurface;
    labelList origId;

    explicit snapshot(const particleSystem& ps)
    :
        position(ps.position()),
        U(ps.U()),
        p(ps.p()),
        freeSurface(ps.freeSurface()),
        origId(ps.origId())
    {}
};


// * * * * * * * * * * * * * * * * Test case * * * * * * * * * * * * * * * * //

//- Time on the test case, started at startTime, writing in the given
//  format and precision
static autoPtr<Time> startAt
(
    const tempCase& tc,
    const scalar startTime,
    const word& format,
    const label precision
)
{
    dictionary entries;
    entries.add("startTime", startTime);
    entries.add("endTime", scalar(10));
    entries.add("deltaT", scalar(0.1));
    entries.add("writeFormat", format);
    entries.add("writePrecision", precision);
    return tc.makeTime(entries);
}


static const word cloudName("water");
static const scalar d0 = 0.005;
static const scalar rho = 998.2;


//- Fill a cloud with 300 particles of full-mantissa values and a
//  non-identity origId (a permutation applied after reset)
static void fill(particleSystem& ps)
{
    const label n = 300;
    std::mt19937 gen(2024);
    std::uniform_real_distribution<double> u(-1, 1);

    List<vector> pts(n);
    forAll(pts, i)
    {
        pts[i] = vector(0.7 + 0.6*u(gen), 0, 0.25 + 0.2*u(gen));
    }
    ps.reset(pts);

    forAll(pts, i)
    {
        ps.U()[i] = vector(u(gen)/3, 0, -std::exp(u(gen))/7);
        ps.p()[i] = 1e4*std::exp(2*u(gen))/3;
        ps.freeSurface()[i] = (u(gen) > 0.6) ? 1 : 0;
    }
    ps.p()[0] = 0;
    ps.p()[1] = -1.0/3.0;
    // Tiny values (OpenFOAM's ascii reader sets |x| < VSMALL = 1e-300 to
    // zero, so nothing below that)
    ps.U()[2] = vector(1.2345678901234567e-200, 0, -2.5e-250);

    labelList newToOld(n);
    forAll(newToOld, i)
    {
        newToOld[i] = (7*i + 3) % n;    // 7 and 300 coprime
    }
    ps.reorder(newToOld);
}


static void checkFiles
(
    const fileName& caseDir,
    const fileName& rel,
    const std::string& tag
)
{
    const fileName dir(caseDir/rel);
    const wordList names({"position", "U", "p", "freeSurface", "origId"});
    bool ok = true;
    std::string missing;
    for (const word& name : names)
    {
        if (!isFile(dir/name))
        {
            ok = false;
            missing += " " + name;
        }
    }
    check
    (
        ok,
        tag + "files <case>/" + rel + "/{position,U,p,freeSurface,origId}"
        " exist"
      + (ok ? "" : ", missing:" + missing)
    );
}


static void checkBitwise
(
    const particleSystem& ps,
    const snapshot& s,
    const std::string& tag
)
{
    check
    (
        ps.found() && ps.size() == s.position.size(),
        tag + "found() with " + std::to_string(ps.size()) + " particles"
    );
    check
    (
        bitwise(ps.position(), s.position) && bitwise(ps.U(), s.U)
     && bitwise(ps.p(), s.p),
        tag + "position, U, p read back bitwise"
    );
    check
    (
        ps.freeSurface() == s.freeSurface && ps.origId() == s.origId,
        tag + "freeSurface, origId read back exactly"
    );
}


//- The FoamFile header of file says format <format>
static void checkHeaderFormat
(
    const fileName& file,
    const std::string& format,
    const std::string& what
)
{
    std::ifstream raw(file);
    std::stringstream ss;
    ss << raw.rdbuf();
    check
    (
        ss.str().find("format      " + format) != std::string::npos
     || ss.str().find("format " + format) != std::string::npos,
        what
    );
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main()
{
    const tempCase tc("Test-lagrangianIO");
    const fileName caseDir(tc.caseDir());

    // ------------------------------------------------------------------ //
    // Binary
    // ------------------------------------------------------------------ //
    autoPtr<snapshot> written;
    {
        autoPtr<Time> runTimePtr(startAt(tc, 0, "binary", 6));
        Time& runTime = runTimePtr();

        {
            particleSystem ps(runTime, cloudName, d0, rho);
            check
            (
                !ps.found() && ps.size() == 0,
                "no files at time 0: empty cloud, found() false"
            );
            check
            (
                std::abs(ps.mass() - rho*d0*d0) < 1e-15*rho*d0*d0
             && std::abs(ps.volume() - d0*d0) < 1e-20
             && ps.d0() == d0 && ps.rho() == rho,
                "mass() = rho d0^2, volume() = d0^2"
            );

            fill(ps);
            written.reset(new snapshot(ps));

            label nFs = 0;
            for (const label f : ps.freeSurface()) nFs += f;
            bool isPerm = true;
            {
                labelList s(ps.origId());
                Foam::sort(s);
                isPerm = (s == identity(ps.size()));
            }
            check
            (
                ps.size() == 300 && nFs > 0 && nFs < 300 && isPerm
             && ps.origId() != identity(ps.size()),
                "cloud of 300 particles, " + std::to_string(nFs)
              + " on the surface, origId a non-identity permutation"
            );

            runTime.setTime(0.5, 5);
            runTime.writeNow();
        }

        checkFiles
        (
            caseDir, fileName("0.5")/cloud::prefix/cloudName, "binary: "
        );

        {
            IFstream is(caseDir/"0.5"/cloud::prefix/cloudName/"p");
            IOobject io
            (
                "p", "0.5", cloud::prefix/cloudName, runTime,
                IOobject::MUST_READ
            );
            check
            (
                io.typeHeaderOk<IOField<scalar>>(false)
             && is.good(),
                "binary: p has a readable FoamFile header"
            );
            checkHeaderFormat
            (
                caseDir/"0.5"/cloud::prefix/cloudName/"p", "binary",
                "binary: header of p says format binary"
            );
        }

        // Same Time, read back at 0.5
        {
            runTime.setTime(0.5, 5);
            particleSystem ps(runTime, cloudName, d0, rho);
            checkBitwise(ps, written(), "binary, same Time at 0.5: ");
        }

        // A time with no files
        {
            runTime.setTime(0.6, 6);
            particleSystem ps(runTime, cloudName, d0, rho);
            check(!ps.found(), "time 0.6 without files: found() false");
        }
    }

    // New Time started at 0.5 (restart)
    {
        autoPtr<Time> runTimePtr(startAt(tc, 0.5, "binary", 6));
        Time& runTime = runTimePtr();
        particleSystem ps(runTime, cloudName, d0, rho);
        checkBitwise(ps, written(), "binary, new Time started at 0.5: ");
    }

    // ------------------------------------------------------------------ //
    // ASCII, writePrecision 17
    // ------------------------------------------------------------------ //
    {
        autoPtr<Time> runTimePtr(startAt(tc, 1, "ascii", 17));
        Time& runTime = runTimePtr();
        {
            particleSystem ps(runTime, cloudName, d0, rho);
            check(!ps.found(), "ascii: no files at time 1 before writing");
            fill(ps);
            runTime.writeNow();
        }
        checkFiles(caseDir, fileName("1")/cloud::prefix/cloudName, "ascii: ");

        checkHeaderFormat
        (
            caseDir/"1"/cloud::prefix/cloudName/"U", "ascii",
            "ascii: header of U says format ascii"
        );

        particleSystem ps(runTime, cloudName, d0, rho);
        const snapshot& s = written();
        const scalar ePos = relErr(ps.position(), s.position);
        const scalar eU = relErr(ps.U(), s.U);
        const scalar eP = relErr(ps.p(), s.p);
        check
        (
            ps.found() && ps.size() == 300 && ePos <= 1e-15 && eU <= 1e-15
         && eP <= 1e-15,
            "ascii, precision 17: position, U, p within 1e-15 relative: "
          + num(ePos) + ", " + num(eU) + ", " + num(eP)
        );
        check
        (
            ps.freeSurface() == s.freeSurface && ps.origId() == s.origId,
            "ascii: freeSurface, origId read back exactly"
        );
        check
        (
            bitwise(ps.position(), s.position) && bitwise(ps.U(), s.U)
         && bitwise(ps.p(), s.p),
            "ascii, precision 17: position, U, p read back bitwise"
        );
    }

    // ------------------------------------------------------------------ //
    // Inconsistent files: FatalError
    // ------------------------------------------------------------------ //
    {
        const fileName from(caseDir/"1"/cloud::prefix/cloudName);
        const fileName to(caseDir/"2"/cloud::prefix/cloudName);
        mkDir(to);
        for (const word name : {"position", "U", "freeSurface", "origId"})
        {
            cp(from/name, to/name);
        }
        {
            std::ofstream os(to/"p");
            os  << "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                << "    class scalarField;\n    object p;\n}\n\n"
                << "3(1 2 3)\n";
        }

        autoPtr<Time> runTimePtr(startAt(tc, 2, "ascii", 17));
        Time& runTime = runTimePtr();

        check
        (
            throwsFatal<Foam::error>
            (
                [&runTime]()
                {
                    particleSystem ps(runTime, cloudName, d0, rho);
                }
            ),
            "p of 3 values with 300 positions: FatalError"
        );
    }

    // ------------------------------------------------------------------ //
    // reset, reorder, remove
    // ------------------------------------------------------------------ //
    {
        autoPtr<Time> runTimePtr(startAt(tc, 5, "ascii", 17));
        Time& runTime = runTimePtr();
        particleSystem ps(runTime, cloudName, d0, rho);

        const List<vector> pts({vector(1, 0, 2), vector(3, 0, 4), vector(5, 0, 6)});
        ps.U() = vector(1, 0, 1);   // sized 0: no effect
        ps.reset(pts);
        check
        (
            ps.size() == 3 && ps.position() == vectorField(pts)
         && ps.U() == vectorField(3, Zero) && ps.p() == scalarField(3, Zero)
         && ps.freeSurface() == labelList(3, Zero)
         && ps.origId() == identity(3),
            "reset(): positions set, U = 0, p = 0, flags 0, origId 0..n-1"
        );

        fill(ps);
        const snapshot before(ps);
        const label n = ps.size();

        // A random permutation
        labelList newToOld(identity(n));
        std::mt19937 gen(7);
        for (label i = n - 1; i > 0; --i)
        {
            std::uniform_int_distribution<label> pick(0, i);
            std::swap(newToOld[i], newToOld[pick(gen)]);
        }
        ps.reorder(newToOld);

        bool ok = (ps.size() == n);
        for (label i = 0; ok && i < n; ++i)
        {
            const label o = newToOld[i];
            ok =
                ps.position()[i] == before.position[o]
             && ps.U()[i] == before.U[o]
             && ps.p()[i] == before.p[o]
             && ps.freeSurface()[i] == before.freeSurface[o]
             && ps.origId()[i] == before.origId[o];
        }
        check(ok, "reorder(newToOld): field[i] = old field[newToOld[i]] for all five fields");

        // Reorder twice (scratch reuse), back to the original order
        labelList oldToNew(n);
        forAll(newToOld, i) oldToNew[newToOld[i]] = i;
        ps.reorder(oldToNew);
        check
        (
            bitwise(ps.position(), before.position) && bitwise(ps.U(), before.U)
         && bitwise(ps.p(), before.p)
         && ps.freeSurface() == before.freeSurface
         && ps.origId() == before.origId,
            "reorder by the inverse permutation restores every field"
        );

        // remove
        boolList drop(n, false);
        label nDrop = 0;
        forAll(drop, i)
        {
            if (i % 7 == 0 || ps.p()[i] > 5000 || i == n - 1)
            {
                drop[i] = true;
                ++nDrop;
            }
        }
        ps.remove(drop);
        bool okRemove = (ps.size() == n - nDrop);
        label k = 0;
        for (label i = 0; okRemove && i < n; ++i)
        {
            if (drop[i]) continue;
            okRemove =
                ps.position()[k] == before.position[i]
             && ps.U()[k] == before.U[i]
             && ps.p()[k] == before.p[i]
             && ps.freeSurface()[k] == before.freeSurface[i]
             && ps.origId()[k] == before.origId[i];
            ++k;
        }
        check
        (
            okRemove && ps.U().size() == ps.size() && ps.p().size() == ps.size()
         && ps.freeSurface().size() == ps.size()
         && ps.origId().size() == ps.size(),
            "remove(): " + std::to_string(nDrop) + " of " + std::to_string(n)
          + " dropped, the others kept in order with all fields"
        );

        // Remove nothing, then everything
        ps.remove(boolList(ps.size(), false));
        const label nKept = ps.size();
        check(nKept == n - nDrop, "remove() of nothing keeps every particle");
        ps.remove(boolList(ps.size(), true));
        check
        (
            ps.size() == 0 && ps.U().empty() && ps.p().empty()
         && ps.freeSurface().empty() && ps.origId().empty(),
            "remove() of everything empties every field"
        );
    }

    return summary(tc);
}


// ************************************************************************* //
