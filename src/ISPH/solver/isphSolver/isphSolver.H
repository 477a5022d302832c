/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Class
    Foam::isphSolver

Description
    One projection-method ISPH time step (seed paper section 2), as a
    pipeline of stages that each live in their own class:

     1. neighbour search: particles sorted by cell (cellList), mirrors
        generated (mirrorParticles), one neighbourList for the step;
     2. predictor, eqs. (5), (10), (11): u* = u + dt (nu lap u + div tau/rho);
     3. free surface, eqs. (17), (18) (freeSurfaceDetector);
     4. PPE, eqs. (8), (13), (14) (ppeAssembler, ppeSolver), warm-started;
     5. corrector, eqs. (7), (9), (12): u = u* + (g - grad p/rho) dt,
        r = r + (u_n + u)/2 dt;
     6. next dt (isphTimeControl).

    Dictionaries: constant/isphProperties (rho, nu, turbulence, cloud name),
    constant/geometryDict (d0, walls, fluid), constant/g, system/isphSchemes
    (kernel, freeSurface, pressureGradient, minPressure, densityRelaxation,
    shifting), system/isphSolution (p, timeStep, output).  When the start
    time holds no particle fields, the particles are created from
    geometryDict.

    Entries of system/isphSchemes read here (beyond kernel, freeSurface and
    shifting, documented in their classes):
    \verbatim
    pressureGradient    symmetric;  // symmetric (eq. 12) | corrected | hybrid
                                    // | surfaceSymmetric | cornerCorrected
    minPressure         0;          // pressures below are clipped [Pa]
    densityRelaxation   0;          // gamma of the density-error source
    densityRelaxationSymmetry 0.02; // ... where the symmetry vector is below
    \endverbatim
    minPressure 0 (default) keeps the gauge pressure non-negative: in a
    free-surface flow negative pressures come from an incomplete kernel
    (thin sheets, the front of a surge) and make particles clump and the
    run blow up.  densityRelaxation adds gamma (n0 - n_i)/(n0 dt^2) to the
    PPE source of particles with a full support (Shao & Lo 2003; Asai et
    al. 2012), which keeps the particle density from drifting.

    A solve that does not converge is reported; maxFailures consecutive
    failures, or a non-finite velocity or pressure, stop the run with a
    clear message after writing the last good state.

    Registered in the Time registry as "isphSolver", so that function
    objects can read the step statistics.

SourceFiles
    isphSolver.C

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
#include "ppeAssembler.H"
#include "ppeSolver.H"
#include "isphTimeControl.H"
#include "particleShifting.H"
#include "rigidBodies.H"
#include "FixedList.H"
#include "Enum.H"
#include "clockValue.H"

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

    //- Stages timed for the benchmark
    enum stage
    {
        NEIGHBOURS,
        BOUNDARIES,
        PREDICTOR,
        FREESURFACE,
        PPEASSEMBLY,
        PPESOLVE,
        CORRECTOR,
        nStages
    };

    static const FixedList<word, nStages> stageNames;

    //- Pressure gradient of the corrector: eq. (12) (symmetric, the
    //  paper's), kernel-gradient corrected (exact for linear p, also at
    //  the free surface; not momentum-conserving), or hybrid (corrected
    //  where the neighbourhood is asymmetric, eq. (12) elsewhere), or
    //  surfaceSymmetric (corrected, but eq. (12) in the surface layer: the
    //  free-surface particles and their fluid neighbours; leaks momentum
    //  where the layer meets the corrected particles in broken water), or
    //  cornerCorrected (eq. (12), but corrected where the support holds
    //  images blended over an obtuse corner)
    enum class gradientType
    {
        symmetric,
        corrected,
        hybrid,
        surfaceSymmetric,
        cornerCorrected
    };

    static const Enum<gradientType> gradientTypeNames;

    //- What the last step did
    struct stepStats
    {
        label nMirror = 0;
        label nSurface = 0;
        label nPairs = 0;
        ppeSolver::performance ppe;
        label ppeIterationsTotal = 0;
        label wallCorrections = 0;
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

        // Physical constants

            vector g_;
            scalar rho_;
            scalar nu_;
            scalar d0_;

        // Models and stages

            rigidBodies bodies_;
            wallGeometry walls_;
            autoPtr<SPHKernel> kernel_;
            particleSystem particles_;
            cellList cells_;
            mirrorParticles mirrors_;
            neighbourList neighbours_;
            freeSurfaceDetector freeSurface_;
            autoPtr<isphTurbulenceModel> turbulence_;
            particleShifting shifting_;
            ppeAssembler ppe_;
            autoPtr<ppeSolver> ppeSolver_;
            isphTimeControl timeControl_;
            autoPtr<vtkParticleOutput> vtk_;

        // Controls

            //- Pressure gradient of the corrector
            gradientType gradientType_;

            //- Relaxation of number-density errors in the PPE source
            scalar densityRelaxation_;

            //- It applies where |symmetry vector| is below this
            scalar densityRelaxationSymmetry_;

            //- Lower bound of the pressure (-GREAT: none)
            scalar minPressure_;

            //- Number density of a particle inside a full lattice
            scalar numberDensity0_;

            label maxFailures_;
            label nFailures_;

            //- Time of the last regular write (the start, at first): the
            //  state an instability that grew over several steps had not
            //  yet reached
            mutable scalar lastWriteTime_;

            //- Check every step that no particle is behind a wall or
            //  inside a body (isphSolution checkParticles; for tests)
            bool checkParticles_;

            //- Particles put back per named wall in the last step
            labelList wallHits_;

            //- Particles that left the domain (removed) since the start
            //  of this run, and the scratch flags
            label nLeft_;
            boolList drop_;

        // Scratch, sized once

            vectorField r0_;
            vectorField U0_;
            scalarField p0_;
            vectorField acc_;
            vectorField gradP_;
            scalarField divU_;
            scalarField pSurface_;
            DynamicField<scalar> pMirror_;
            DynamicField<scalar> x_;
            DynamicField<scalar> xTrial_;
            labelList order_;

        //- Statistics of the last step
        stepStats stats_;

        //- Accumulated wall time per stage [s]
        FixedList<scalar, nStages> stageTime_;


    // Private Member Functions

        //- Read a mandatory case dictionary
        IOobject dictIO(const word& name, const fileName& instance) const;

        //- Read constant/g
        vector readGravity() const;

        //- sqrt(2 |g| H), H the height of the walls (scales maxSpeed)
        scalar fallSpeed() const;

        //- Create the particles from geometryDict
        void createParticles();

        //- Stage 1: sort, mirrors, neighbour list
        void searchNeighbours();

        //- Stage 2: u* (no pressure, no gravity)
        void predict(const scalar dt);

        //- Number density of an interior particle of the d0 lattice
        scalar latticeNumberDensity() const;

        //- Add the density-error source to divU_ (stabilisation)
        void addDensityRelaxation(const scalar dt);

        //- Assemble and solve the PPE for the walls' current accelerations
        //  into x_ (warm start xGuess); false when it failed for good
        bool solvePPE(const scalar dt, const scalarField& xGuess);

        //- Mirror pressures for fluid pressures p (pMirror_)
        void mirrorPressures(const scalarField& p);

        //- Fluid force on every body for the fluid pressures p
        List<vector> bodyForces(const scalarField& p);

        //- Stage 4: PPE and body motion; false when the PPE failed
        bool solvePressure(const scalar dt);

        //- Move the bodies' walls to the end of the step
        void moveBodies();

        //- Stage 5
        void correct(const scalar dt);

        //- Push back particles that crossed a wall in this step
        label enforceWalls(const scalar dt);

        //- Remove the particles that left the domain (walls' bounding box
        //  with margins); logged
        void removeLeftDomain();

        //- FatalError if a particle is behind a wall or inside a body
        void checkParticlesInFluid() const;

        //- Restore the state of the step start, write it and stop
        void stopUnstable(const string& reason);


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
                return nLeft_;
            }

            const isphTimeControl& timeControl() const
            {
                return timeControl_;
            }

            const FixedList<scalar, nStages>& stageTime() const
            {
                return stageTime_;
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
