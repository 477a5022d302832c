/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "bodyMotion.H"
#include "planar.H"

namespace Foam
{
    defineTypeNameAndDebug(bodyMotion, 0);
    defineRunTimeSelectionTable(bodyMotion, dictionary);
}


Foam::bodyMotion::bodyMotion(const dictionary& dict)
:
    direction_(dict.getOrDefault<vector>("direction", vector(1, 0, 0)))
{
    isph::makePlanar(direction_);
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'direction' " << direction_ << " of the motion of body "
            << dict.parent().dictName() << " must not be zero in x-z"
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
}


Foam::autoPtr<Foam::bodyMotion> Foam::bodyMotion::New(const dictionary& dict)
{
    const word motionType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(motionType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "bodyMotion",
            motionType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<bodyMotion>(cstrIter()(dict));
}


// ************************************************************************* //
