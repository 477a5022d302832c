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

#include "threadGovernor.H"
#include "MinMax.H"
#include "IOstreams.H"

#include <dirent.h>
#include <cstdio>
#include <cstdlib>
#include <omp.h>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::threadGovernor::runQueueWait()
{
    DIR* dir = opendir("/proc/self/task");
    if (!dir)
    {
        return -1;
    }

    double waitNs = 0;
    bool found = false;
    char path[64];
    while (const dirent* entry = readdir(dir))
    {
        if (entry->d_name[0] < '0' || entry->d_name[0] > '9')
        {
            continue;
        }
        std::snprintf
        (
            path, sizeof(path), "/proc/self/task/%s/schedstat", entry->d_name
        );
        if (FILE* f = std::fopen(path, "r"))
        {
            unsigned long long run = 0, wait = 0;
            if (std::fscanf(f, "%llu %llu", &run, &wait) == 2)
            {
                waitNs += wait;
                found = true;
            }
            std::fclose(f);
        }
    }
    closedir(dir);

    return found ? 1e-9*waitNs : -1;
}


void Foam::threadGovernor::setThreads(const label n, const scalar w)
{
    if (n == threads_)
    {
        return;
    }

    Info<< "threadGovernor: " << n << " thread(s) (run-queue wait "
        << w << " per thread-second";
    if (n < threads_)
    {
        Info<< ": the cores are shared; all again in " << backoff_ << " s";
    }
    Info<< ")" << endl;

    threads_ = n;
    omp_set_num_threads(n);
    ++nChanges_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::threadGovernor::threadGovernor(const dictionary& dict)
:
    adapt_(dict.getOrDefault<bool>("adapt", true)),
    waitLimit_
    (
        dict.getCheckOrDefault<scalar>("waitLimit", 0.1, scalarMinMax(0, 1))
    ),
    interval_
    (
        dict.getCheckOrDefault<scalar>("interval", 0.25, scalarMinMax::ge(0))
    ),
    retry_(dict.getCheckOrDefault<scalar>("retry", 20, scalarMinMax::ge(0))),
    maxThreads_(omp_get_max_threads()),
    threads_(maxThreads_),
    backoff_(retry_),
    lastWall_(std::chrono::steady_clock::now()),
    lastWait_(adapt_ ? runQueueWait() : -1),
    droppedAt_(lastWall_),
    nChanges_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::threadGovernor::update()
{
    if (!adapt_ || maxThreads_ < 2 || lastWait_ < 0)
    {
        return;
    }

    const auto now = std::chrono::steady_clock::now();
    const scalar dWall =
        std::chrono::duration<double>(now - lastWall_).count();
    if (dWall < interval_)
    {
        return;
    }

    const scalar wait = runQueueWait();
    if (wait < 0)
    {
        lastWait_ = -1;
        return;
    }
    const scalar w = (wait - lastWait_)/(dWall*threads_);
    lastWall_ = now;
    lastWait_ = wait;

    if (threads_ > 1 && w > waitLimit_)
    {
        droppedAt_ = now;
        setThreads(1, w);
    }
    else if (threads_ == 1)
    {
        const scalar since =
            std::chrono::duration<double>(now - droppedAt_).count();
        if (since >= backoff_)
        {
            // Try all threads again; a new drop doubles the wait
            backoff_ = min(2*backoff_, 16*retry_);
            setThreads(maxThreads_, w);
        }
    }
    else if (w < 0.5*waitLimit_)
    {
        backoff_ = retry_;
    }
}


// ************************************************************************* //
