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
    Foam::fpeGuard

Description
    Floating-point traps off for the lifetime of the object, on the calling
    thread and on every OpenMP thread; the environment of each is restored
    on destruction.  OpenFOAM traps division by zero, invalid operations and
    overflow (FOAM_SIGFPE, trapFpe).  A Krylov solver divides by inner
    products that vanish at a breakdown: without traps that gives a
    non-finite residual, which ppeSolver reports as a failed solve, instead
    of killing the run.  Only the linear solves of the PPE construct one;
    the physics runs with the traps that OpenFOAM set.

    A thread keeps its floating-point environment from one parallel region
    to the next, so the guard visits every thread of the default team
    (at most 256).

\*---------------------------------------------------------------------------*/

#ifndef fpeGuard_H
#define fpeGuard_H

#include <fenv.h>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class fpeGuard Declaration
\*---------------------------------------------------------------------------*/

class fpeGuard
{
    static const int maxThreads = 256;
    fenv_t env_[maxThreads];
    fenv_t master_;

public:

    fpeGuard(const fpeGuard&) = delete;
    void operator=(const fpeGuard&) = delete;

    //- Hold (and clear) the floating-point environment of every thread
    fpeGuard()
    {
        feholdexcept(&master_);
        #pragma omp parallel
        {
            int tid = 0;
            #ifdef _OPENMP
            tid = omp_get_thread_num();
            #endif
            if (tid < maxThreads) feholdexcept(&env_[tid]);
        }
    }

    //- Restore it
    ~fpeGuard()
    {
        #pragma omp parallel
        {
            int tid = 0;
            #ifdef _OPENMP
            tid = omp_get_thread_num();
            #endif
            if (tid < maxThreads)
            {
                feclearexcept(FE_ALL_EXCEPT);
                fesetenv(&env_[tid]);
            }
        }
        feclearexcept(FE_ALL_EXCEPT);
        fesetenv(&master_);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
