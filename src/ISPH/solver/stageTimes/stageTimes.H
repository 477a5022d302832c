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
    Foam::stageTimes

Description
    Wall time accumulated per stage of the time step, for the benchmark
    (isphLandslideFoam -stageTimes).  A stageTimes::timer adds the time of
    its scope to one stage:
    \verbatim
    {
        stageTimes::timer t(times, stageTimes::PREDICTOR);
        ...
    }
    \endverbatim

SourceFiles
    stageTimes.C

\*---------------------------------------------------------------------------*/

#ifndef stageTimes_H
#define stageTimes_H

#include "FixedList.H"
#include "word.H"
#include "Ostream.H"

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class stageTimes Declaration
\*---------------------------------------------------------------------------*/

class stageTimes
{
public:

    //- The stages of isphSolver::evolve(), in their order
    enum stage
    {
        NEIGHBOURS,
        BOUNDARIES,
        PREDICTOR,
        FREESURFACE,
        PPEASSEMBLY,
        PPESOLVE,
        CORRECTOR,
        SHIFTING,
        BODIES,
        WALLPUTBACK,
        SINK,
        STABILITY,
        nStages
    };

    static const FixedList<word, nStages> names;


    //- Adds the wall time of its lifetime to one stage
    class timer
    {
        std::chrono::steady_clock::time_point start_;
        scalar& sum_;

    public:

        timer(stageTimes& times, const stage s)
        :
            start_(std::chrono::steady_clock::now()),
            sum_(times.seconds_[s])
        {}

        timer(const timer&) = delete;
        void operator=(const timer&) = delete;

        ~timer()
        {
            sum_ += std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - start_
            ).count();
        }
    };


private:

    // Private Data

        FixedList<scalar, nStages> seconds_;


public:

    // Constructors

        stageTimes()
        :
            seconds_(scalar(0))
        {}


    // Member Functions

        //- Seconds spent in stage s
        scalar operator[](const stage s) const
        {
            return seconds_[s];
        }

        //- Seconds in all stages
        scalar total() const;

        //- One line per stage: name, seconds, share of the total
        void print(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
