/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
Class
    Foam::vtkParticleOutput

Description
    VTK PolyData output of the particles at write times (PLACEHOLDER: being
    implemented).

SourceFiles
    vtkParticleOutput.C

\*---------------------------------------------------------------------------*/

#ifndef vtkParticleOutput_H
#define vtkParticleOutput_H

#include "particleSystem.H"
#include "mirrorParticles.H"

namespace Foam
{

class Time;

class vtkParticleOutput
{
    const Time& runTime_;
    word cloudName_;

public:

    vtkParticleOutput
    (
        const Time& runTime,
        const word& cloudName,
        const dictionary& dict
    );

    void write
    (
        const particleSystem& particles,
        const mirrorParticles& mirrors
    ) const;
};

} // End namespace Foam

#endif
