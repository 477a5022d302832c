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
    Foam::freeSurfaceDetector

Description
    Free-surface particles, seed paper section 2.3.3, eqs. (17) and (18).
    Particle i is a surface particle when

        (n_i < numberDensityThreshold and S_i >= symmetryThreshold)
     or (scanRegion and S_i >= symmetryThreshold and no mirror in the
         support of i)
     or nAll_i < sparseThreshold
     or 1 + N_i < sparseNeighbours          (only when sparseNeighbours > 0)
     or n_i < isolatedThreshold
     or 1 + F_i < sparseFluidFraction N_0

    with n_i = sum_j W_ij V_j, self included, over the fluid neighbours
    (eq. 17), nAll_i the same sum with the mirror neighbours, S_i the
    symmetry measure (eq. 18, fluid and mirror neighbours), N_i the
    number of neighbours (fluid and mirror, i excluded), F_i the number of
    fluid neighbours (i excluded) and N_0 the number of sites of the d0
    lattice in a full support (21 at h = 1.3 d0).

    - The symmetry test: a particle next to a wall, whose fluid
      neighbourhood is cut by the wall, is a candidate that its mirror
      images make symmetric again, so walls make no false surface
      particles, while the leading edge of a flow along a bed, asymmetric
      even with its mirrors, is a surface particle.
    - sparseThreshold (default half numberDensityThreshold): a lone splash
      particle has an empty, trivially symmetric neighbourhood.  A higher
      value (0.8) also takes spray and torn water for surface, so that it
      carries the surface pressure rather than an interior pressure that
      the divergence-free PPE does not correct as the particles spread.
    - isolatedThreshold (default 0.35, fluid neighbours only; a lone
      particle has 0.27, one in a single-layer film on a wall 0.53, one in
      a 90 degree corner 0.58): a droplet lying on a wall sees its own
      image right under it, which makes its neighbourhood look symmetric
      and complete; its PPE row, coupled to the water only through a
      neighbour at the edge of the support, would give it an unbounded
      pressure.  Such a particle is surface whatever its mirrors.
    - sparseFluidFraction (default 0.25: fewer than 5.25 of 21, so at
      most 5 fluid particles, itself included; 0 is off): a support
      this sparse in fluid holds no water for the PPE to act on, whatever
      the mirrors.
      Two spray particles 0.3 h apart, with a third at the edge of their
      support, have a fluid number density of 0.51 (above
      isolatedThreshold, the pair counts almost twice) and look symmetric;
      as inner particles their PPE rows, tied to the water only through
      that edge, give them an unbounded pressure (460 MPa).  Counts of
      fluid particles in the support of the lattice, itself included:
      interior 21, flat free surface 13, flat wall 13 (its 8 mirrors
      apart), 90 degree corner 8, single-row film on a wall 5.  Mirrors
      are not counted: a particle lying on a wall sees its own image and
      those of its few fluid neighbours, which make the support look full.
      Such a particle, and one below isolatedThreshold, is flagged 2
      (the freeSurface field): it gets the Dirichlet pressure, and the
      reaction of a wall it lies on is surfaceWallContact's.
    - sparseNeighbours (off by default: 0; a full support at h = 1.3 d0
      holds 21 lattice sites, a flat free surface about 13): two particles
      close together in a sheet of spray, with one more at the edge of
      their support, pass the number density and symmetry tests as inner
      particles, and their PPE rows, tied to the water only through that
      edge, give them an unbounded pressure.  Its limit: a lone surface
      particle resting over a wall has no pressure from below and may fall
      freely while the shifting holds it, which brings the time step down.

    The symmetry measure is the norm of sum_j V_j (r_ij/d0) W_ij, invariant
    under mirroring and rotation; the printed scalar sum of x_ij + z_ij
    (symmetryMeasure printed) is not.

    Dirichlet value (surfacePressure): the paper sets p = 0 at the surface
    particles ("zero").  A surface particle stands half a spacing below the
    surface it represents, so "halfSpacing" (the default) sets instead the
    hydrostatic value p = rho max(0, -g.n) d0/2 with n the outward unit
    normal (the direction of the symmetry vector); still water then has the
    exact pressure rho g (H - z) down to the top row.

    Fluid cut off from every surface particle (a small blob with no
    particle flagged by the tests above) would make the PPE singular: in a
    connected set of fluid particles (by kernel support) that holds no
    surface particle, every particle is flagged when the set has at most 50
    particles, and otherwise the highest one, which fixes the pressure
    level of the set.

    scanRegion (on by default) takes every asymmetric particle
    (S_i >= symmetryThreshold) away from the walls for a candidate,
    whatever its number density, and confirms every candidate found by
    the tests above with
    the umbrella-shaped scan region of
    Marrone et al. (2010, CMAME 199): with n the outward normal (the
    direction of the symmetry vector), h = scanRadius d0 and T = r_i + h n,
    the particle stays on the surface only if no neighbour j (fluid or
    mirror) lies in the region
        |r_j - r_i| >= sqrt(2) h  and  |r_j - T| < h,   or
        |r_j - r_i| <  sqrt(2) h  and  |t.(r_j - T)| + |n.(r_j - T)| < h
    (t the tangent).  Deep inside the water a defect of the neighbourhood
    (a lattice site doubled or missing among the mirrors at an obtuse
    corner) makes a small asymmetry but leaves the scan region full; at a
    real surface the region above the particle is empty.  It is on by
    default because walls that cut the particle lattice (a tank rotated
    by 30 degrees, tests/verification/rotatedTank) have mirror images off
    the lattice, which leave the particles next to them asymmetric (S_i up
    to 0.21): without the scan 76 of its 2,364 particles, along the walls,
    are false surface particles, whose Dirichlet pressure pulls the bed
    pressure down by 70 %, and the still water blows up within 0.4 s.
    The number density alone does not exempt a particle from the scan:
    the top row of a leading crest whose particles have clumped (two of
    them 0.43 d0 apart) has the number density of the interior and would
    be inner, with an interior pressure (4,800 Pa in
    tests/stability/slideOnSurface) where nothing lies above it.  Next to
    a wall (a mirror in the support) the number density still decides:
    where the mirrors are incomplete (at a corner, or where a telescopic
    piece of an incline has shrunk to nothing under a slide,
    tests/verification/slideAtToe) the scan region looks empty although
    the wall fills it.  An isolated
    or sparse particle (n_i < isolatedThreshold, or the sparse-fluid
    test) is not submitted to the scan.

    \verbatim
    freeSurface                     // in system/isphSchemes
    {
        numberDensityThreshold  0.9;        // in [0, 1]
        symmetryThreshold       0.1;        // >= 0
        symmetryMeasure         vector;     // vector | printed
        surfacePressure         halfSpacing;// halfSpacing | zero
        sparseThreshold         0.45;       // default: half the above
        isolatedThreshold       0.35;       // fluid neighbours only
        sparseNeighbours        0;          // off; e.g. 6: fewer is surface
        sparseFluidFraction     0.25;       // of a full support; 0: off
        scanRegion              yes;        // confirm by the scan region
        scanRadius              1.3;        // h/d0, in [0.5, 3]
    }
    \endverbatim

    Limits: the default thresholds are set for a lattice spacing d0 with
    h = 1.3 d0; the flags are found anew every step, from that step's
    neighbour list alone.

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

    //- The flag of a surface particle whose support is too sparse for a
    //  PPE row (isolatedThreshold, sparseFluidFraction); 1 is any other
    //  surface particle, 0 an inner one
    static constexpr label sparse = 2;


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

        //- A particle with fewer fluid particles (itself included) in its
        //  support than this fraction of a full support is a surface
        //  particle
        scalar sparseFluidFraction_;

        //- Sites of the d0 lattice in a full support
        label nLattice_;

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

        //- Construct from the freeSurface dictionary and the support
        //  radius of the kernel in units of d0 (2.6 at h = 1.3 d0)
        explicit freeSurfaceDetector
        (
            const dictionary& dict,
            const scalar supportByD0 = 2.6
        );


    // Member Functions

        //- Flag free-surface particles (1; 2 where the support is too
        //  sparse for a PPE row: n_i < isolatedThreshold or the
        //  sparse-fluid test) and inner ones (0); returns the number of
        //  surface particles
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
