/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Class
    Foam::freeSurfaceDetector

Description
    Free-surface particles, seed paper section 2.3.3, eqs. (17) and (18):
    a particle is a surface candidate when its number density
    sum_j W_ij V_j (self included, fluid neighbours only) is below
    numberDensityThreshold; a candidate whose neighbourhood is symmetric
    (symmetry measure below symmetryThreshold, mirror particles included)
    is an inner particle after all, unless its number density with the
    mirrors is below sparseThreshold (default half numberDensityThreshold:
    a lone splash particle, whose empty neighbourhood is trivially
    symmetric).  A higher sparseThreshold (0.8) also takes for surface
    particles the spray and the torn water of a violent flow, so that they
    carry the surface pressure instead of an interior pressure that the
    divergence-free PPE does not correct as the particles spread.  A
    particle whose fluid-only number density is below isolatedThreshold
    (default 0.35: a particle alone, or with one neighbour at the edge of
    its support; a lone particle has 0.27, one in a single-layer film on a
    wall 0.53, one in a 90 degree corner 0.58) is a surface particle
    whatever its mirrors: a droplet left lying on a wall sees its own image
    right under it, which makes its neighbourhood look symmetric and its
    number density with the mirrors complete, and its PPE row, coupled to
    the water only through a neighbour at the edge of the support, then
    gave it 1.5 MPa and 18 m/s in one step (on the dam's crest, C-1 at
    d0 = 0.02 m).  Optionally (sparseNeighbours, off by default: 0) a
    particle with fewer than sparseNeighbours particles in its support,
    fluid and mirror, itself included, is a surface particle too (a full
    support at h = 1.3 d0 holds 21 lattice sites, a flat free surface
    about 13; 6 is the value tried): two particles 0.3 h apart in a sheet
    of spray, with one more at the edge of their support, have a number
    density of 0.51, above sparseThreshold, and a symmetry measure of
    0.09, below symmetryThreshold, so both are inner particles, and their
    PPE rows, tied to the water only through that edge, gave them 460 MPa
    and 168 m/s in one step (C-1 at d0 = 0.005 m, 1.62 s, on the run-up
    over the incline; sparseNeighbours 6 takes that step).  It is off by
    default because with 6 the aerial Heinrich case at d0 = 0.02 m left a
    lone particle lying 0.7 d0 over the stopped wedge: a surface particle
    with no pressure from below, its velocity grew in free fall to
    15 m/s while the shifting held its position, and the Courant limit
    took the time step down with it (12,104 steps instead of 3,679).  So
    a particle next to a wall, whose
    fluid neighbourhood is cut by the wall, is a candidate that its mirror
    images make symmetric again: walls make no false surface particles,
    while the leading edge of a flow along a bed, asymmetric even with its
    mirrors, is a surface particle.  Surface particles get a Dirichlet
    condition in the PPE.

    The symmetry measure is the norm of sum_j V_j (r_ij/d0) W_ij, invariant
    under mirroring and rotation (reading notes); the printed scalar sum of
    x_ij + z_ij is available as symmetryMeasure printed.

    Dirichlet value (surfacePressure): the paper sets p = 0 at the surface
    particles.  A surface particle stands half a spacing below the surface
    it represents, so "halfSpacing" (the default) sets instead the
    hydrostatic value p = rho max(0, -g.n) d0/2 with n the outward unit
    normal (the direction of the symmetry vector); still water then has the
    exact pressure rho g (H - z) down to the top row.  "zero" is the paper's
    condition.

    Fluid cut off from every surface particle (a droplet or a small blob of
    fluid with no particle flagged by eqs. (17) and (18), e.g. a particle
    left alone on a wall, whose only neighbour is its own mirror image)
    would make the PPE singular: in a connected set of fluid particles (by
    kernel support) that holds no surface particle, every particle is
    flagged when the set has at most 50 particles, and otherwise the
    highest one, which fixes the pressure level of the set.

    scanRegion (optional, off by default) confirms every surface particle
    found by eqs. (17) and (18) with the umbrella-shaped scan region of
    Marrone et al. (2010, CMAME 199): with n the outward normal (the
    direction of the symmetry vector), h = scanRadius d0 and T = r_i + h n,
    the particle stays on the surface only if no neighbour j (fluid or
    mirror) lies in the region
        |r_j - r_i| >= sqrt(2) h  and  |r_j - T| < h,   or
        |r_j - r_i| <  sqrt(2) h  and  |t.(r_j - T)| + |n.(r_j - T)| < h
    (t the tangent).  Deep inside the water a defect of the neighbourhood
    (a lattice site doubled or missing among the mirrors at an obtuse
    corner) makes a small asymmetry but leaves the scan region full, so the
    particle is not taken for a surface particle; at a real surface the
    region above the particle is empty.

    \verbatim
    freeSurface                     // in system/isphSchemes
    {
        numberDensityThreshold  0.9;
        symmetryThreshold       0.1;
        symmetryMeasure         vector;     // vector | printed
        surfacePressure         halfSpacing;// halfSpacing | zero
        sparseThreshold         0.45;       // default: half the above
        isolatedThreshold       0.35;       // fluid neighbours only
        sparseNeighbours        0;          // off; 6: fewer is surface
        scanRegion              no;         // confirm by the scan region
        scanRadius              1.3;        // h/d0 of the scan region
    }
    \endverbatim

SourceFiles
    freeSurfaceDetector.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceDetector_H
#define freeSurfaceDetector_H

#include "neighbourList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class freeSurfaceDetector Declaration
\*---------------------------------------------------------------------------*/

class freeSurfaceDetector
{
public:

    enum class measureType
    {
        vectorNorm,
        printed
    };

    static const Enum<measureType> measureTypeNames;

    enum class surfacePressureType
    {
        zero,
        halfSpacing
    };

    static const Enum<surfacePressureType> surfacePressureTypeNames;


private:

    // Private Data

        scalar numberDensityThreshold_;
        scalar symmetryThreshold_;
        measureType measure_;
        surfacePressureType surfacePressure_;
        scalar sparseThreshold_;

        //- Fluid-only number density below which a particle is a surface
        //  particle whatever its mirrors (a droplet on a wall)
        scalar isolatedThreshold_;

        //- A particle with fewer particles (fluid and mirror, itself
        //  included) in its support is a surface particle
        label sparseNeighbours_;

        bool scanRegion_;
        scalar scanRadius_;

        //- Scratch: connected sets of fluid particles (union-find)
        labelList parent_;
        labelList setSurface_;
        labelList setSize_;
        labelList setTop_;

        //- Scratch: number density, symmetry vector and measure
        scalarField numberDensity_;
        scalarField numberDensityAll_;
        vectorField symmetryVector_;
        scalarField symmetry_;


    // Private Member Functions

        //- Flag the fluid cut off from the surface (see Description);
        //  returns the number of particles flagged
        label flagIsolated
        (
            const neighbourList& nl,
            const UList<vector>& r,
            labelList& flags
        );

        //- True when the scan region of particle i holds no neighbour
        bool scanRegionEmpty
        (
            const neighbourList& nl,
            const label i,
            const vector& n,
            const scalar h
        ) const;


public:

    // Constructors

        //- Construct from the freeSurface dictionary
        explicit freeSurfaceDetector(const dictionary& dict);


    // Member Functions

        //- Flag free-surface particles (1) and inner ones (0); returns the
        //  number of surface particles
        label detect
        (
            const neighbourList& nl,
            const scalar V,
            const scalar W0,
            const scalar d0,
            const UList<vector>& r,
            labelList& flags
        );

        //- Dirichlet pressure of every particle (used where flags = 1)
        //  for gravity g and density rho, from the last detect()
        void surfacePressure
        (
            const labelUList& flags,
            const vector& g,
            const scalar rho,
            const scalar d0,
            scalarField& pSurface
        ) const;

        //- Number density (fluid neighbours) of the last detect()
        const scalarField& numberDensity() const
        {
            return numberDensity_;
        }

        //- Number density with the mirror neighbours of the last detect()
        const scalarField& numberDensityAll() const
        {
            return numberDensityAll_;
        }

        //- Symmetry vector of the last detect()
        const vectorField& symmetryVector() const
        {
            return symmetryVector_;
        }

        scalar symmetryThreshold() const
        {
            return symmetryThreshold_;
        }

        scalar numberDensityThreshold() const
        {
            return numberDensityThreshold_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
