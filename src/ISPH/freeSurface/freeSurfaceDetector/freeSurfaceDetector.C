/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "freeSurfaceDetector.H"
#include "sphOperators.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::freeSurfaceDetector::measureType>
Foam::freeSurfaceDetector::measureTypeNames
({
    { measureType::vectorNorm, "vector" },
    { measureType::printed, "printed" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceDetector::freeSurfaceDetector(const dictionary& dict)
:
    numberDensityThreshold_
    (
        dict.getCheckOrDefault<scalar>
        (
            "numberDensityThreshold",
            0.9,
            scalarMinMax(0, 1)
        )
    ),
    symmetryThreshold_
    (
        dict.getCheckOrDefault<scalar>
        (
            "symmetryThreshold",
            0.1,
            scalarMinMax::ge(0)
        )
    ),
    measure_
    (
        measureTypeNames.getOrDefault
        (
            "symmetryMeasure",
            dict,
            measureType::vectorNorm
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::freeSurfaceDetector::detect
(
    const neighbourList& nl,
    const scalar V,
    const scalar W0,
    const scalar d0,
    labelList& flags
)
{
    const label n = nl.nFluid();

    isph::numberDensity(nl, V, W0, numberDensity_);

    if (measure_ == measureType::vectorNorm)
    {
        isph::symmetryMeasure(nl, V, d0, symmetry_);
    }
    else
    {
        isph::symmetryMeasurePrinted(nl, V, d0, symmetry_);
    }

    flags.setSize(n);
    label nSurface = 0;

    #pragma omp parallel for schedule(static) reduction(+:nSurface)
    for (label i = 0; i < n; ++i)
    {
        const bool surface =
            numberDensity_[i] < numberDensityThreshold_
         && symmetry_[i] >= symmetryThreshold_;

        flags[i] = surface ? 1 : 0;
        nSurface += flags[i];
    }

    return nSurface;
}


// ************************************************************************* //
