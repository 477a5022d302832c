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
#include <unistd.h>
#include <cstring>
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


Foam::scalar Foam::threadGovernor::busySeconds(scalar& self)
{
    self = -1;
    const scalar tick = sysconf(_SC_CLK_TCK);
    if (tick <= 0)
    {
        return -1;
    }

    unsigned long long user = 0, nice = 0, sys = 0, idle = 0, iowait = 0,
        irq = 0, softirq = 0;
    FILE* f = std::fopen("/proc/stat", "r");
    if (!f)
    {
        return -1;
    }
    const int nRead = std::fscanf
    (
        f, "cpu %llu %llu %llu %llu %llu %llu %llu",
        &user, &nice, &sys, &idle, &iowait, &irq, &softirq
    );
    std::fclose(f);
    if (nRead != 7)
    {
        return -1;
    }

    // utime and stime: fields 14 and 15 of /proc/self/stat, after the
    // command name in parentheses
    f = std::fopen("/proc/self/stat", "r");
    if (!f)
    {
        return -1;
    }
    char buf[1024];
    const size_t len = std::fread(buf, 1, sizeof(buf) - 1, f);
    std::fclose(f);
    buf[len] = '\0';
    const char* p = std::strrchr(buf, ')');
    unsigned long long utime = 0, stime = 0;
    if
    (
        !p
     || std::sscanf
        (
            p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu",
            &utime, &stime
        ) != 2
    )
    {
        return -1;
    }

    self = (utime + stime)/tick;
    return (user + nice + sys + irq + softirq)/tick;
}


void Foam::threadGovernor::setThreads(const label n, const scalar w)
{
    if (n == threads_)
    {
        return;
    }

    Info<< "threadGovernor: " << n << " thread(s) (run-queue wait "
        << w << " per thread-second, other processes " << others_
        << " cores";
    if (n < threads_)
    {
        Info<< ": the cores are shared; all again once they are free, or"
            << " in " << backoff_ << " s";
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
    otherLoadLimit_
    (
        dict.getCheckOrDefault<scalar>
        (
            "otherLoadLimit", 0.25, scalarMinMax::ge(0)
        )
    ),
    lastWall_(std::chrono::steady_clock::now()),
    lastWait_(adapt_ ? runQueueWait() : -1),
    lastBusy_(-1),
    lastSelf_(-1),
    others_(0),
    droppedAt_(lastWall_),
    nChanges_(0)
{
    if (adapt_)
    {
        lastBusy_ = busySeconds(lastSelf_);
    }
}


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

    // Cores used by other processes (negative: unknown)
    scalar self = -1;
    const scalar busy = busySeconds(self);
    others_ =
        (busy >= 0 && lastBusy_ >= 0)
      ? max((busy - lastBusy_ - (self - lastSelf_))/dWall, scalar(0))
      : -1;
    lastBusy_ = busy;
    lastSelf_ = self;
    // Where /proc/stat cannot be read, the run-queue wait decides alone
    const bool othersBusy = (others_ < 0) || (others_ > otherLoadLimit_);

    if (threads_ > 1 && w > waitLimit_ && othersBusy)
    {
        droppedAt_ = now;
        setThreads(1, w);
    }
    else if (threads_ == 1)
    {
        const scalar since =
            std::chrono::duration<double>(now - droppedAt_).count();
        if (others_ >= 0 && !othersBusy && since >= 4*interval_)
        {
            // The other processes have gone: all threads again
            backoff_ = retry_;
            setThreads(maxThreads_, w);
        }
        else if (since >= backoff_)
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
