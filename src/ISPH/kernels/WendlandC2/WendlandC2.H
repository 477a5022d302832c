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
    Foam::SPHKernels::WendlandC2

Description
    Wendland C2 kernel in 2D (Wendland 1995; Dehnen & Aly 2012), q = r/h:

        W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1)    0 <= q < 2

    Not in the seed paper: an alternative with no pairing instability.

SourceFiles
    WendlandC2.C

\*---------------------------------------------------------------------------*/

#ifndef SPHKernels_WendlandC2_H
#define SPHKernels_WendlandC2_H

#include "SPHKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPHKernels
{

/*---------------------------------------------------------------------------*\
                         Class WendlandC2 Declaration
\*---------------------------------------------------------------------------*/

class WendlandC2
:
    public SPHKernel
{
    // Private Data

        //- 7/(4 pi h^2)
        const scalar sigma_;


public:

    //- Runtime type information
    TypeName("WendlandC2");


    // Constructors

        //- Construct from coefficients and smoothing length
        WendlandC2(const dictionary& dict, const scalar h);


    //- Destructor
    virtual ~WendlandC2() = default;


    // Member Functions

        virtual scalar qMax() const
        {
            return 2;
        }

        virtual scalar W(const scalar r) const;

        virtual scalar dWdr(const scalar r) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPHKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
