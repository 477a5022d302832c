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
-------------------------------------------------------------------------------
Class
    Foam::threadGovernor

Description
    Sets the number of OpenMP threads to what the cores can give: all
    (OMP_NUM_THREADS, or one per core) while the run has the cores to
    itself, one while it shares them with other runs.

    With more busy threads than cores (two runs on a 2-core machine, say)
    a team of threads waits at every barrier for a member that the kernel
    has descheduled, and the run slows down many times over (two coarse C-1
    runs at once, d0 = 0.03 m to 2 s: 56 s each against 8.5 s alone; with
    the governor 10.6 and 11.4 s, and 8.9 s for one run on one thread).
    Once per `interval` seconds of wall time the governor reads the
    run-queue wait of the run's threads (the second field of
    /proc/self/task/<tid>/schedstat: the time they were ready to run but
    had no core) and divides it by the wall time and the number of threads:

        w = d(sum of run-queue waits) / (dt_wall n_threads).

    A run can wait for a core without anyone else on the machine: a thread
    woken at the start of a parallel loop waits while its core finishes
    something else (with the many short loops of the GAMG solver, w is 0.15
    to 0.2 with nothing else running).  So the governor also reads the CPU
    time of the whole machine (/proc/stat) and of the run (/proc/self/stat)
    and takes the difference for the cores that other processes use,

        c = (d(busy CPU time) - d(the run's CPU time)) / dt_wall.

    It drops to one thread when w is above waitLimit and c above
    otherLoadLimit.  At one thread it takes all threads again once c is
    below otherLoadLimit (after at least four intervals), or after `retry`
    seconds, doubling that wait each time the cores are still shared (up
    to 16 retry).  Where /proc/stat is not readable the run-queue wait
    decides alone; where schedstat is not readable, or with adapt off, the
    thread count is left alone.  The results do not depend on the
    thread count (the solvers' blocks are a fixed count and their sums run
    in a fixed order: tests/regression/threadCount), so the governor
    changes the speed of a run, never its answer.

    Entries: the threads dictionary of system/isphSolution (optional)
    \verbatim
    threads
    {
        adapt       yes;    // one thread while the cores are shared
        waitLimit   0.1;    // run-queue wait per thread and second
        otherLoadLimit 0.25; // cores used by other processes
        interval    0.25;   // [s] of wall time between two readings
        retry       20;     // [s] before all threads are tried again
    }
    \endverbatim

SourceFiles
    threadGovernor.C

\*---------------------------------------------------------------------------*/

#ifndef threadGovernor_H
#define threadGovernor_H

#include "dictionary.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class threadGovernor Declaration
\*---------------------------------------------------------------------------*/

class threadGovernor
{
    // Private Data

        const bool adapt_;
        const scalar waitLimit_;
        const scalar interval_;
        const scalar retry_;

        //- Threads while the run has the cores to itself
        const label maxThreads_;

        //- Threads now
        label threads_;

        //- Seconds before all threads are tried again
        scalar backoff_;

        const scalar otherLoadLimit_;

        //- Last reading: wall time and run-queue wait [s]
        std::chrono::steady_clock::time_point lastWall_;
        scalar lastWait_;

        //- Last reading: busy CPU time of the machine and of the run [s]
        scalar lastBusy_;
        scalar lastSelf_;

        //- Cores used by other processes over the last interval (-1:
        //  unknown)
        scalar others_;

        //- Wall time of the last drop to one thread
        std::chrono::steady_clock::time_point droppedAt_;

        //- Changes of the thread count so far
        label nChanges_;


    // Private Member Functions

        //- Sum of the run-queue waits of this process's threads [s];
        //  negative where schedstat cannot be read
        static scalar runQueueWait();

        //- Busy CPU time of the machine [s], and the run's into self;
        //  negative where /proc cannot be read
        static scalar busySeconds(scalar& self);

        void setThreads(const label n, const scalar w);


public:

    // Constructors

        //- Construct from the threads dictionary of system/isphSolution
        explicit threadGovernor(const dictionary& dict);


    // Member Functions

        //- Called once a step: read the run-queue wait when an interval
        //  has passed, and set the thread count
        void update();

        label threads() const
        {
            return threads_;
        }

        label nChanges() const
        {
            return nChanges_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
