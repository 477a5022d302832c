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
    isphLandslideFoam

Description
    Incompressible SPH (projection method, mirror-particle walls) solver for
    free-surface flows with landslides, after the seed paper of the project
    (coupled ISPH model of landslide-induced surge waves and dam
    overtopping).  2D in the x-z plane.

    The physics lives in libISPH (isphSolver); this main only runs the time
    loop.  Case files: constant/{g,isphProperties,geometryDict},
    system/{controlDict,isphSchemes,isphSolution}.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "isphSolver.H"
#include "controlDictCheck.H"
#include "peakMemory.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Incompressible SPH solver for landslide-generated waves and dam"
        " overtopping (2D, x-z plane)"
    );
    argList::noParallel();
    argList::addBoolOption
    (
        "stageTimes",
        "print the wall time of each stage at the end"
    );

    #include "setRootCase.H"
    checkControlDict(args.path());
    #include "createTime.H"
    checkRunInterval(runTime);

    isphSolver solver(runTime);

    if (!solver.timeControl().restarted())
    {
        // The initial particles, for ParaView and for a restart from 0
        runTime.writeNow();
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        solver.setDeltaT();

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        solver.evolve();

        runTime.write();

        Info<< "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
            << "  ClockTime = " << runTime.elapsedClockTime() << " s"
            << nl << endl;
    }

    solver.timeControl().printLimits(Info);
    solver.energy().print(Info);

    if (args.found("stageTimes"))
    {
        Info<< "Time per stage:" << nl;
        solver.printStageTimes(Info);
        Info<< "PPE iterations " << solver.stats().ppeIterationsTotal << nl
            << "Peak resident memory " << peakResidentMB() << " MB" << nl;
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
