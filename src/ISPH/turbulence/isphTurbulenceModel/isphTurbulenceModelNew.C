/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "isphTurbulenceModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::isphTurbulenceModel> Foam::isphTurbulenceModel::New
(
    const dictionary& dict
)
{
    const word modelType(dict.getOrDefault<word>("model", "laminar"));

    Info<< "Selecting turbulence model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "isphTurbulenceModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<isphTurbulenceModel>(cstrIter()(dict));
}


// ************************************************************************* //
