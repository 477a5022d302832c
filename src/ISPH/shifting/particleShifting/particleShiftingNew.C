/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::particleShifting> Foam::particleShifting::New
(
    const dictionary& dict
)
{
    const word shiftingType(dict.getOrDefault<word>("type", "none"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(shiftingType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "shifting",
            shiftingType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<particleShifting>(cstrIter()(dict));
}


// ************************************************************************* //
