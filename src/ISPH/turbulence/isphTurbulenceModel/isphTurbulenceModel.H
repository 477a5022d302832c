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
    Foam::isphTurbulenceModel

Description
    Sub-particle-scale turbulence, selected in constant/isphProperties:

    \verbatim
    turbulence
    {
        model       SPS;    // laminar (default) | SPS
        Cs          0.1;    // SPS: Smagorinsky constant, eq. (4), default
        CI          0.00066;// SPS: k = CI d0^2 |S|^2 (Lo & Shao), default
    }
    \endverbatim

    The model adds (1/rho) div tau (eq. 11) to the predictor's acceleration.
    "laminar" adds nothing and costs nothing.

SourceFiles
    isphTurbulenceModel.C
    isphTurbulenceModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef isphTurbulenceModel_H
#define isphTurbulenceModel_H

#include "neighbourList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class isphTurbulenceModel Declaration
\*---------------------------------------------------------------------------*/

class isphTurbulenceModel
{
public:

    //- Runtime type information
    TypeName("isphTurbulenceModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            isphTurbulenceModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        isphTurbulenceModel() = default;

        //- No copy construct
        isphTurbulenceModel(const isphTurbulenceModel&) = delete;

        //- No copy assignment
        void operator=(const isphTurbulenceModel&) = delete;


    // Selectors

        //- Select from the turbulence dictionary (entry "model")
        static autoPtr<isphTurbulenceModel> New(const dictionary& dict);


    //- Destructor
    virtual ~isphTurbulenceModel() = default;


    // Member Functions

        //- False when the model adds nothing (the stage is skipped)
        virtual bool active() const = 0;

        //- Add (1/rho) div tau to acc for velocities U (mirrors Umirror)
        virtual void addStressDivergence
        (
            const neighbourList& nl,
            const mirrorParticles& mirrors,
            const wallGeometry& walls,
            const scalar m,
            const scalar rho,
            const scalar d0,
            const UList<vector>& U,
            const UList<vector>& Umirror,
            vectorField& acc
        ) = 0;

        //- Largest eddy viscosity of the last evaluation
        virtual scalar nutMax() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
