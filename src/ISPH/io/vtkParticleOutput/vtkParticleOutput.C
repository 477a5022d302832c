#include "vtkParticleOutput.H"
#include "Time.H"

Foam::vtkParticleOutput::vtkParticleOutput
(
    const Time& runTime,
    const word& cloudName,
    const dictionary&
)
:
    runTime_(runTime),
    cloudName_(cloudName)
{}

void Foam::vtkParticleOutput::write
(
    const particleSystem&,
    const mirrorParticles&
) const
{}
