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
    Foam::waterFlux

Description
    The water flux of a VOF run through every face, for the measurements
    that integrate it in time (vofOvertopping, vofWaterVolume): the MULES
    flux of the step, alphaPhi0.<phase> (the flux that moved the phase
    fraction), or, without it, phi times the upwind phase fraction.  Also
    the names the function objects default to, and the mesh's thickness
    (a 2D x-z mesh, one cell thick in y).

SourceFiles
    waterFlux.C

\*---------------------------------------------------------------------------*/

#ifndef waterFlux_H
#define waterFlux_H

#include "fvMesh.H"
#include "surfaceFields.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class waterFlux
{
    // Private Data

        const fvMesh& mesh_;
        word alphaName_;
        word alphaPhiName_;
        word phiName_;


public:

    //- From the entries alpha (alpha.water), alphaPhi (alphaPhi0.<phase>)
    //  and phi (phi) of a function object's dictionary
    waterFlux(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        const word& alphaName() const
        {
            return alphaName_;
        }

        const word& alphaPhiName() const
        {
            return alphaPhiName_;
        }

        //- The phase fraction is there (not so in a mesh utility)
        bool hasAlpha() const;

        //- A flux is there (not so in postProcess on a written time)
        bool hasFlux() const;

        //- The water flux of every face [m3/s]
        tmp<surfaceScalarField> flux() const;

        //- Water in the domain, sum alpha V [m3]
        scalar inDomain() const;

        //- The mesh's extent in y (FatalIOError in dict when zero)
        static scalar thickness(const fvMesh& mesh, const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
