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
    Foam::pressureGradientScheme

Description
    The pressure gradient of the corrector, chosen per particle from two
    forms (both in sphOperators.H):

      - eq. (12), symmetric:
            (grad p/rho)_i = sum_j m (p_i/rho^2 + p_j/rho^2) grad W_ij
        momentum-conserving, and its p_i sum_j grad W_ij term keeps the
        particles apart; it is not exact for a linear pressure where the
        kernel is incomplete, and its stiffness p_i/(rho h^2) limits the time
        step (isphTimeControl pressureNumber);
      - corrected (kernel-gradient correction, Bonet & Lok 1999):
            (grad p/rho)_i = B_i^-1 sum_j V (p_j - p_i) grad W_ij / rho,
            B_i = sum_j V grad W_ij (r_j - r_i)
        exact for a linear pressure, also at the free surface and at walls;
        not momentum-conserving.

    Entry of system/isphSchemes:
    \verbatim
    pressureGradient    surfaceSymmetric;   // surfaceSymmetric (default)
                                    // | symmetric | corrected | cornerCorrected
    \endverbatim
      - symmetric: eq. (12) everywhere (the paper; tutorials/damBreak);
      - corrected: corrected everywhere; exact for still water whose
        free surface is a lattice row, but where the surface crosses the
        lattice (a tank rotated by 30 degrees) its particles pair up and
        the run blows up within 0.6 s;
      - surfaceSymmetric (default): eq. (12) in the surface layer (the
        surface particles and their fluid neighbours), where its repulsion
        keeps the surface particles from pairing, corrected below it
        (still water stays still at any depth and at any angle of its
        walls to the lattice);
      - cornerCorrected: eq. (12), but corrected where the support holds a
        mirror blended over an obtuse corner (weight below 1), whose images
        do not complete the kernel (tests/verification/pressureLimit).

    compute() also returns the largest pressure that acted through eq. (12)
    in the step, which sets the time-step limit of eq. (12).  With
    DebugSwitches { pressureGradientScheme 1; } in system/controlDict the
    corrector prints, every step, the particle that had it: its position,
    pressure, sqrt(p/rho) (the limit is pressureNumber h over it) and its
    fluid, surface and mirror neighbours.

SourceFiles
    pressureGradientScheme.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradientScheme_H
#define pressureGradientScheme_H

#include "neighbourList.H"
#include "mirrorParticles.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class pressureGradientScheme Declaration
\*---------------------------------------------------------------------------*/

class pressureGradientScheme
{
public:

    //- Runtime type information (the debug switch)
    ClassName("pressureGradientScheme");

    //- Where the corrected form replaces eq. (12)
    enum class schemeType
    {
        symmetric,
        corrected,
        surfaceSymmetric,
        cornerCorrected
    };

    static const Enum<schemeType> schemeTypeNames;


private:

    // Private Data

        schemeType type_;


    // Private Member Functions

        //- True where particle i takes the corrected form
        inline bool corrected
        (
            const neighbourList& nl,
            const mirrorParticles& mirrors,
            const labelUList& surface,
            const label i
        ) const;


public:

    // Constructors

        //- Construct from system/isphSchemes (entry pressureGradient)
        explicit pressureGradientScheme(const dictionary& schemes);


    // Member Functions

        schemeType type() const
        {
            return type_;
        }

        const word& name() const
        {
            return schemeTypeNames[type_];
        }

        //- (grad p/rho)_i of every fluid particle into gradP, for fluid
        //  pressures p and mirror pressures pMirror; particle mass m and
        //  volume V.  Returns the largest p_i of the particles that took
        //  eq. (12) (0 when none did).
        scalar compute
        (
            const neighbourList& nl,
            const mirrorParticles& mirrors,
            const labelUList& surface,
            const scalar m,
            const scalar V,
            const scalar rho,
            const UList<scalar>& p,
            const UList<scalar>& pMirror,
            UList<vector>& gradP
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
