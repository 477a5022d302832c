/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "stageTimes.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::FixedList<Foam::word, Foam::stageTimes::nStages>
Foam::stageTimes::names
({
    "neighbourSearch",
    "boundaries",
    "predictor",
    "freeSurface",
    "ppeAssembly",
    "ppeSolve",
    "corrector",
    "shifting",
    "bodies",
    "wallPutBack",
    "sink",
    "stability"
});


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::stageTimes::total() const
{
    scalar sum = 0;
    for (const scalar s : seconds_)
    {
        sum += s;
    }
    return sum;
}


void Foam::stageTimes::print(Ostream& os) const
{
    const scalar sum = max(total(), VSMALL);
    forAll(names, stagei)
    {
        os  << "    " << names[stagei] << " " << seconds_[stagei] << " s ("
            << 100*seconds_[stagei]/sum << " %)" << nl;
    }
}


// ************************************************************************* //
