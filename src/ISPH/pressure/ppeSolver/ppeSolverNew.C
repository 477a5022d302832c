/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "ppeSolver.H"

Foam::autoPtr<Foam::ppeSolver> Foam::ppeSolver::New(const dictionary& dict)
{
    const word solverType(dict.getOrDefault<word>("solver", "BiCGStabILU"));

    Info<< "Selecting PPE solver " << solverType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(solverType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "ppeSolver",
            solverType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<ppeSolver>(cstrIter()(dict));
}


// ************************************************************************* //
