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
    Foam::isphSolver

Description
    The projection-method ISPH time step of the seed paper (section 2) as
    the list of its stages; evolve() calls each in turn, each is a class of
    its own and is timed (isphLandslideFoam -stageTimes):

     1. neighbourSearch  particles sorted by cell, one neighbourList for the
                         step (cellList, neighbourList)
     2. boundaries       mirror particles of every wall (mirrorParticles)
     3. predictor        u*, eqs. (5), (10), (11) (predictor)
     4. freeSurface      eqs. (17), (18) and the surface's Dirichlet value
                         (freeSurfaceDetector)
     5. ppeAssembly,     eqs. (8), (13), (14), warm-started
        ppeSolve         (pressureEquation: ppeSource, ppeAssembler,
                         ppeSolver); with bodies, eq. (16) solved with it
                         (bodyPressureCoupling)
     6. corrector        eqs. (7), (9), (12) (corrector,
                         pressureGradientScheme); the walls' reaction
                         on surface particles (surfaceWallContact)
     7. shifting         optional (particleShifting: none | Fickian)
     8. bodies           the bodies' walls to the end of the step
     9. wallPutBack      particles that crossed a wall go back (wallPutBack)
    10. stability        finite values, runaway speed, energy made
                         (stabilityMonitor, energyWatch)
    11. sink             particles that left the domain or entered a sink
                         region (particleSink)
    12. next dt          CFL, viscous, force and pressure limits
                         (isphTimeControl, from setDeltaT())

    Dictionaries: constant/isphProperties (rho, nu, turbulence, cloud),
    constant/geometryDict (d0, walls, fluid, bodies), constant/g,
    system/isphSchemes (kernel, freeSurface, pressureGradient, minPressure,
    densityRelaxation, shifting), system/isphSolution (p, timeStep,
    output, checkParticles).  When the start time holds no particle fields,
    the particles are created from geometryDict.  Entries read here:
    \verbatim
    // system/isphSchemes
    minPressure         0;      // pressures below are clipped [Pa]
    // system/isphSolution
    checkParticles      false;  // stop when a particle is behind a wall
    \endverbatim
    minPressure 0 (default) keeps the gauge pressure non-negative: in a
    free-surface flow negative pressures come from an incomplete kernel
    (thin sheets, the front of a surge) and make particles clump.
    The other entries are documented in the classes that read them.

    Registered in the Time registry as "isphSolver", so that function
    objects can read the step statistics.

SourceFiles
    isphSolver.C
    isphSolverStages.C

\*---------------------------------------------------------------------------*/

#ifndef isphSolver_H
#define isphSolver_H

#include "IOdictionary.H"
#include "particleSystem.H"
#include "wallGeometry.H"
#include "SPHKernel.H"
#include "cellList.H"
#include "mirrorParticles.H"
#include "neighbourList.H"
#include "freeSurfaceDetector.H"
#include "isphTurbulenceModel.H"
#include "predictor.H"
#include "pressureEquation.H"
#include "corrector.H"
#include "particleShifting.H"
#include "rigidBodies.H"
#include "bodyPressureCoupling.H"
#include "wallPutBack.H"
#include "surfaceWallContact.H"
#include "particleSink.H"
#include "isphTimeControl.H"
#include "stabilityMonitor.H"
#include "energyWatch.H"
#include "stageTimes.H"
#include "threadGovernor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class vtkParticleOutput;

/*---------------------------------------------------------------------------*\
                         Class isphSolver Declaration
\*---------------------------------------------------------------------------*/

class isphSolver
:
    public regIOobject
{
public:

    //- What the last step did
    struct stepStats
    {
        label nMirror = 0;
        label nSurface = 0;
        label nPairs = 0;
        ppeSolver::performance ppe;
        label ppeIterationsTotal = 0;
        label wallCorrections = 0;
        label surfaceContacts = 0;
        scalar Umax = 0;
    };


private:

    // Private Data

        Time& runTime_;

        // Dictionaries

            IOdictionary isphProperties_;
            IOdictionary geometryDict_;
            IOdictionary isphSchemes_;
            IOdictionary isphSolution_;

        //- A laminar nu whose viscous step limit needs more steps than
        //  this to endTime is refused (the paper-resolution C-1 takes
        //  21,733)
        static constexpr scalar maxViscousSteps = 1e7;

        // Physical constants

            vector g_;
            scalar rho_;
            scalar nu_;
            scalar d0_;

        // Geometry and particles

            rigidBodies bodies_;
            wallGeometry walls_;
            autoPtr<SPHKernel> kernel_;
            particleSystem particles_;

        // The stages, in their order

            cellList cells_;
            mirrorParticles mirrors_;
            neighbourList neighbours_;
            autoPtr<isphTurbulenceModel> turbulence_;
            predictor predictor_;
            freeSurfaceDetector freeSurface_;
            pressureEquation pressure_;
            bodyPressureCoupling bodyCoupling_;
            corrector corrector_;
            autoPtr<particleShifting> shifting_;
            wallPutBack wallPutBack_;
            isphTimeControl timeControl_;
            stabilityMonitor monitor_;
            energyWatch energy_;
            particleSink sink_;
            autoPtr<vtkParticleOutput> vtk_;

        // Controls

            //- Lower bound of the pressure (-GREAT: none)
            scalar minPressure_;

            //- Check every step that no particle is behind a wall or
            //  inside a body (isphSolution checkParticles; for tests)
            bool checkParticles_;

        // Scratch, sized once

            labelList order_;

        //- Statistics of the last step
        stepStats stats_;

        //- Wall time per stage
        stageTimes stageTimes_;

        //- OpenMP threads: all, or one while the cores are shared
        threadGovernor threadGovernor_;


    // Private Member Functions

        //- Read a mandatory case dictionary
        IOobject dictIO(const word& name, const fileName& instance) const;

        //- On a restart: the d0 of the run that wrote the state is the
        //  case's (FatalIOError naming d0 otherwise)
        void checkRestartSpacing() const;

        //- Read constant/g
        vector readGravity() const;

        //- sqrt(2 |g| H), H the height of the walls (scales maxSpeed)
        scalar fallSpeed() const;

        //- Create the particles from geometryDict
        void createParticles();

        //- The log's list of the stages and their options
        void printStages() const;


        // Stages of evolve() (isphSolverStages.C)

            //- 1, 2: sort, mirrors, neighbour list
            void searchNeighbours();

            //- 3: u*
            void predict(const scalar dt);

            //- 4: free-surface flags and the Dirichlet values
            void detectFreeSurface();

            //- 5: the pressure, with the bodies' motion; false when the
            //  PPE failed for good
            bool solvePressure(const scalar dt);

            //- 6: eqs. (7), (9)
            void correct(const scalar dt);

            //- 7: particle shifting (when active)
            void shift(const scalar dt);

            //- 8: move the bodies' walls to the end of the step
            void moveBodies();

            //- 9: put back particles that crossed a wall in this step
            void putBack(const scalar dt);

            //- 10: stop the run if the step went unstable
            void checkStability();

            //- 11: remove the particles that left the domain
            void removeLeftDomain();


public:

    //- Runtime type information
    TypeName("isphSolver");


    // Constructors

        //- Construct from Time, reading the case dictionaries
        explicit isphSolver(Time& runTime);

        //- No copy construct
        isphSolver(const isphSolver&) = delete;

        //- No copy assignment
        void operator=(const isphSolver&) = delete;


    //- Destructor
    virtual ~isphSolver();


    // Member Functions

        // Access

            const particleSystem& particles() const
            {
                return particles_;
            }

            particleSystem& particles()
            {
                return particles_;
            }

            const wallGeometry& walls() const
            {
                return walls_;
            }

            const rigidBodies& bodies() const
            {
                return bodies_;
            }

            const SPHKernel& kernel() const
            {
                return kernel_();
            }

            const mirrorParticles& mirrors() const
            {
                return mirrors_;
            }

            const neighbourList& neighbours() const
            {
                return neighbours_;
            }

            const vector& g() const
            {
                return g_;
            }

            scalar rho() const
            {
                return rho_;
            }

            scalar nu() const
            {
                return nu_;
            }

            const stepStats& stats() const
            {
                return stats_;
            }

            //- Particles removed since the start because they left the
            //  domain (the sink)
            label nRemoved() const
            {
                return sink_.nRemoved();
            }

            const isphTimeControl& timeControl() const
            {
                return timeControl_;
            }

            const energyWatch& energy() const
            {
                return energy_;
            }

            const stageTimes& stageTime() const
            {
                return stageTimes_;
            }


        // Evolution

            //- Choose deltaT for the next step (call before ++runTime)
            void setDeltaT();

            //- Take one step (call after ++runTime)
            void evolve();

            //- Build the neighbour list and flags of the current state only
            //  (no motion): for tests and post-processing
            void update();


        // Write

            //- Write VTK output at write times
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;

            virtual bool writeData(Ostream&) const
            {
                return true;
            }

            //- Print the time per stage
            void printStageTimes(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
