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
    Foam::fv::rigidPolygon

Group
    grpVOFSlide

Description
    A rigid solid polygon in a fixed 2D mesh, fixed or moving as prescribed
    (the slide and the incline of a VOF twin of an ISPH landslide run), by
    Brinkman penalisation: in the momentum equation of every cell that the
    polygon covers,

        rho dU/dt + ... = ... - chi (rho_max/tau) (U - U_s)

    with chi the fraction of the cell's area (its face in the x-z plane)
    inside the convex polygon (the face clipped by the polygon's edges),
    tau a relaxation time much shorter than a time step, and U_s the
    solid's velocity, the displacement of this time step over the step:

        U_s = (d(t) - d(t - dt))/dt.

    with rho_max the largest density in the domain (the water's: a solid
    full of air is held as firmly as one full of water).  The sink is
    implicit (fvm::Sp), so any tau is stable; in the pressure equation a
    covered cell's 1/A is about tau/rho_max, so the pressure gradient
    barely moves it: its velocity is the solid's to about tau/dt.  The polygon (points, at t = 0, in the
    x-z plane) is translated by d(t), read from a table ('motion') of
    tabulated6DoFMotion's format (etc/bodyStateToMotion.py writes it from
    the ISPH run's bodyState.dat: the same kinematics for both solvers);
    the rotations of the table must be zero.  Before the table's first
    time and after its last the solid is at those ends.  Without 'motion'
    the solid is fixed (U_s = 0): an incline on a Cartesian mesh, which
    keeps the mesh orthogonal (a mesh fitted to a 46-degree incline, its
    columns fanning out from it, lets interFoam's air cells along the
    incline reach hundreds of m/s in the first step).

    Each time step the log gives the solid's displacement and velocity,
    the volume it covers and the water inside it (the sum of chi alpha.water
    V over its cells; a solid moves its content with it, so water inside
    it is water it does not displace).

    Limits: a 2D mesh in x-z, one cell thick (a cell's shape is its face
    normal to y); a convex polygon (checked); the air inside a solid moves
    with it (the VOF field is advected with U = U_s there), and its edge is
    resolved to a cell: water can fill the part of a cell at its edge that
    the solid does not cover.

Usage
    In constant/fvOptions (or system/fvOptions):
    \verbatim
    slide
    {
        type            rigidPolygon;
        libs            (VOFSlide);
        fields          (U);
        points          ((-0.6275 0 0.65) (-0.3765 0 0.65) (-0.3765 0 0.39));
        motion          "$FOAM_CASE/constant/slideMotion.dat";
        tau             1e-5;       // [s]
    }
    incline
    {
        type            rigidPolygon;
        libs            (VOFSlide);
        fields          (U);
        points          ((-0.77 0 0) (0 0 0) (-0.77 0 0.8));
    }
    \endverbatim

    \table
        Property    | Description                            | Required | Default
        fields      | the velocity                           | yes      |
        points      | the polygon at t = 0                   | yes      |
        motion      | table of (t ((dx dy dz) (0 0 0)))      | no       | fixed
        tau         | relaxation time [s]                    | no       | 1e-5
    \endtable

SourceFiles
    rigidPolygon.C

\*---------------------------------------------------------------------------*/

#ifndef fv_rigidPolygon_H
#define fv_rigidPolygon_H

#include "fvOption.H"
#include "pointField.H"
#include "scalarList.H"
#include "vector2D.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                        Class rigidPolygon Declaration
\*---------------------------------------------------------------------------*/

class rigidPolygon
:
    public option
{
    // Private Data

        //- The polygon at t = 0
        pointField points0_;

        //- The motion: times and displacements
        scalarList times_;
        List<vector> displacements_;

        //- Relaxation time
        scalar tau_;

        //- Every cell's face in the x-z plane (its points' x and z, in
        //  order) and its area
        List<List<vector2D>> cellFace_;
        scalarList cellArea_;

        //- The covered cells and their fractions, and the solid's
        //  velocity, at the time of updatedTime_
        labelList cells_;
        scalarList chi_;
        vector Us_;
        scalar updatedTime_;


    // Private Member Functions

        //- Displacement at time t (linear in the table, clamped)
        vector displacement(const scalar t) const;

        //- Area of poly (x-z) inside the convex polygon clip
        //  (counter-clockwise)
        static scalar clippedArea
        (
            const List<vector2D>& poly,
            const List<vector2D>& clip
        );

        //- The covered cells and U_s at the current time
        void update();

        //- The source -chi k (U - U_s), k = rho/tau (rho: 1 when null)
        void addPenalty(const volScalarField* rho, fvMatrix<vector>& eqn);

        //- No copy construct
        rigidPolygon(const rigidPolygon&) = delete;

        //- No copy assignment
        void operator=(const rigidPolygon&) = delete;


public:

    //- Runtime type information
    TypeName("rigidPolygon");


    // Constructors

        rigidPolygon
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~rigidPolygon() = default;


    // Member Functions

        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
