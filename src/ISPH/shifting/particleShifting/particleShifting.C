/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "particleShifting.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::particleShifting::nearSurfaceType>
Foam::particleShifting::nearSurfaceTypeNames
({
    { nearSurfaceType::tangential, "tangential" },
    { nearSurfaceType::full, "full" },
});

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleShifting::particleShifting(const dictionary& dict)
:
    active_(false),
    A_(dict.getCheckOrDefault<scalar>("A", 2, scalarMinMax(0, 10))),
    maxShift_
    (
        dict.getCheckOrDefault<scalar>("maxShift", 0.1, scalarMinMax(0, 1))
    ),
    nearSurface_
    (
        nearSurfaceTypeNames.getOrDefault
        (
            "nearSurface",
            dict,
            nearSurfaceType::tangential
        )
    ),
    maxApplied_(0)
{
    const word type(dict.getOrDefault<word>("type", "none"));
    if (type == "Fickian")
    {
        active_ = true;
    }
    else if (type != "none")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown shifting type '" << type << "' in entry 'type';"
            << " valid types: 2(none Fickian)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleShifting::shift
(
    const neighbourList& nl,
    const scalar V,
    const scalar h,
    const scalar d0,
    const scalar dt,
    const UList<vector>& U,
    const labelUList& freeSurface,
    const UList<vector>& symmetryVector,
    const scalar symmetryThreshold,
    UList<vector>& r
)
{
    const label n = nl.nFluid();
    const scalar maxDr = maxShift_*d0;
    const bool tangential = (nearSurface_ == nearSurfaceType::tangential);
    scalar maxApplied = 0;

    #pragma omp parallel for schedule(static) reduction(max:maxApplied)
    for (label i = 0; i < n; ++i)
    {
        // grad C, and the surface normal the free-surface neighbours see
        vector gradC(Zero);
        vector nSurface(Zero);
        for (label pairI = nl.begin(i); pairI < nl.end(i); ++pairI)
        {
            gradC += nl.gradW(pairI);

            const label j = nl.j(pairI);
            if (tangential && !nl.isMirror(j) && freeSurface[j])
            {
                const scalar magSj = mag(symmetryVector[j]);
                if (magSj > VSMALL)
                {
                    nSurface += (nl.W(pairI)/magSj)*symmetryVector[j];
                }
            }
        }
        gradC *= V;

        vector dr = -(A_*h*mag(U[i])*dt)*gradC;

        const vector& s = symmetryVector[i];
        const scalar magS = mag(s);
        const scalar magN = mag(nSurface);
        if (magS >= symmetryThreshold)
        {
            const vector nHat = s/magS;
            dr -= (dr & nHat)*nHat;
        }
        else if (magN > VSMALL)
        {
            const vector nHat = nSurface/magN;
            dr -= (dr & nHat)*nHat;
        }
        dr.y() = 0;

        const scalar magDr = mag(dr);
        if (magDr > maxDr)
        {
            dr *= maxDr/magDr;
        }

        r[i] += dr;
        maxApplied = std::max(maxApplied, min(magDr, maxDr)/d0);
    }

    maxApplied_ = maxApplied;
}


// ************************************************************************* //
