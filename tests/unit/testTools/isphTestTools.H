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
Namespace
    Foam::isphTest

Description
    Header-only harness shared by the unit tests tests/unit/Test-*:
    - testCounter: counts checks and prints one line "PASS: ..." or
      "FAIL: ..." per check and the closing line "N passed, M failed";
      check() and summary() use the counter of the program, and summary()
      returns the exit status (0 when all passed, 1 otherwise);
    - num(): a number as text with 6 significant digits;
    - throwsFatal<Err>(f): whether f() raises a FatalError of type Err
      (Foam::error or Foam::IOerror) with exceptions on for its duration;
    - tempCase: a temporary case /tmp/<name>-XXXXXX/case (exit status 1
      when it cannot be created); it writes its system/controlDict
      (defaultControlDict() with a dictionary of entries overriding it)
      and constructs a Time on it without argList; summary(tempCase)
      removes the folder when all passed and says where it is kept
      otherwise.

    Use from a test's Make/options with EXE_INC = ... -I../testTools

SourceFiles
    isphTestTools.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef isphTestTools_H
#define isphTestTools_H

#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "dictionary.H"
#include "error.H"

#include <cstdlib>
#include <sstream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace isphTest
{

/*---------------------------------------------------------------------------*\
                         Class testCounter Declaration
\*---------------------------------------------------------------------------*/

class testCounter
{
    label nPass_ = 0;
    label nFail_ = 0;

public:

    //- Count a check and print "PASS: what" or "FAIL: what"; returns ok
    bool check(const bool ok, const std::string& what)
    {
        if (ok)
        {
            ++nPass_;
            Info<< "PASS: " << what.c_str() << endl;
        }
        else
        {
            ++nFail_;
            Info<< "FAIL: " << what.c_str() << endl;
        }
        return ok;
    }

    label nPass() const
    {
        return nPass_;
    }

    label nFail() const
    {
        return nFail_;
    }

    //- 0 when every check passed, 1 otherwise
    int exitCode() const
    {
        return (nFail_ == 0) ? 0 : 1;
    }

    //- Print the closing line "N passed, M failed"; returns exitCode()
    int summary() const
    {
        Info<< Foam::nl << nPass_ << " passed, " << nFail_ << " failed"
            << endl;
        return exitCode();
    }
};


//- The counter of the program
inline testCounter& counter()
{
    static testCounter c;
    return c;
}


//- Count and print a check with the counter of the program
inline bool check(const bool ok, const std::string& what)
{
    return counter().check(ok, what);
}


//- Print the closing line of the program; returns its exit status
inline int summary()
{
    return counter().summary();
}


//- A number as text, 6 significant digits
inline std::string num(const double x)
{
    std::ostringstream os;
    os.precision(6);
    os << x;
    return os.str();
}


//- Whether f() raises a FatalError or FatalIOError of type Err (an error
//  of another type is false); exceptions are on while f runs
template<class Err, class F>
inline bool throwsFatal(F&& f)
{
    const bool oldError = FatalError.throwExceptions();
    const bool oldIOError = FatalIOError.throwExceptions();
    bool threw = false;
    try
    {
        f();
    }
    catch (const Foam::error& err)
    {
        threw = (dynamic_cast<const Err*>(&err) != nullptr);
    }
    FatalError.throwExceptions(oldError);
    FatalIOError.throwExceptions(oldIOError);
    return threw;
}


/*---------------------------------------------------------------------------*\
                          Class tempCase Declaration
\*---------------------------------------------------------------------------*/

//- A temporary case root/case with root = /tmp/<name>-XXXXXX
class tempCase
{
    fileName root_;
    word caseName_;

public:

    //- Create the folder; when that fails print "FAIL: cannot create a
    //  temporary folder" and exit with status 1
    explicit tempCase(const std::string& name)
    :
        caseName_("case")
    {
        std::string tmpl("/tmp/" + name + "-XXXXXX");
        if (!mkdtemp(&tmpl[0]))
        {
            Info<< "FAIL: cannot create a temporary folder" << endl;
            std::exit(1);
        }
        root_ = tmpl;
    }

    const fileName& root() const
    {
        return root_;
    }

    const word& caseName() const
    {
        return caseName_;
    }

    fileName caseDir() const
    {
        return root_/caseName_;
    }

    //- The controlDict entries written unless overridden
    static dictionary defaultControlDict()
    {
        dictionary dict;
        dict.add("application", word("isphLandslideFoam"));
        dict.add("startFrom", word("startTime"));
        dict.add("startTime", scalar(0));
        dict.add("stopAt", word("endTime"));
        dict.add("endTime", scalar(1));
        dict.add("deltaT", scalar(0.1));
        dict.add("writeControl", word("timeStep"));
        dict.add("writeInterval", label(1));
        dict.add("purgeWrite", label(0));
        dict.add("writeFormat", word("ascii"));
        dict.add("writePrecision", label(6));
        dict.add("writeCompression", word("off"));
        dict.add("timeFormat", word("general"));
        dict.add("timePrecision", label(6));
        dict.add("runTimeModifiable", word("false"));
        return dict;
    }

    //- Write <case>/system/controlDict: the defaults, with entries
    //  overriding them
    void writeControlDict(const dictionary& entries) const
    {
        dictionary dict(defaultControlDict());
        for (const entry& e : entries)
        {
            dict.set(e);
        }

        mkDir(caseDir()/"system");
        OFstream os(caseDir()/"system"/"controlDict");
        os  << "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            << "    class dictionary;\n    object controlDict;\n}\n\n";
        dict.write(os, false);
    }

    //- Write the controlDict and construct a Time on the case (no
    //  argList, no function objects, no libs)
    autoPtr<Time> makeTime(const dictionary& controlDictEntries) const
    {
        writeControlDict(controlDictEntries);
        return autoPtr<Time>
        (
            new Time
            (
                Time::controlDictName, root_, caseName_,
                "system", "constant", false, false
            )
        );
    }
};


//- Print the closing line; remove the temporary case when every check
//  passed, otherwise say where it is kept.  Returns the exit status.
inline int summary(const tempCase& tc)
{
    const int status = summary();
    if (status == 0)
    {
        rmDir(tc.root());
    }
    else
    {
        Info<< "Output kept in " << tc.root() << endl;
    }
    return status;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace isphTest
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
