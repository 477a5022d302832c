/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "neighbourList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourList::neighbourList()
:
    nFluid_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::neighbourList::build
(
    const UList<vector>& rFluid,
    const mirrorParticles& mirrors,
    const wallGeometry& walls,
    const SPHKernel& kernel,
    const cellList& cells
)
{
    nFluid_ = rFluid.size();
    const UList<vector>& rMirror = mirrors.position();
    const UList<label>& element = mirrors.element();
    const UList<scalar>& weight = mirrors.weight();
    const scalar support = kernel.support();
    const scalar support2 = support*support;
    const label nx = cells.nx();
    const label nz = cells.nz();
    const labelUList& sorted = cells.sorted();

    offset_.setSize(nFluid_ + 1);

    // Visit the neighbours of i: f(j, rij, r2)
    auto visit = [&](const label i, auto&& f)
    {
        const vector& ri = rFluid[i];
        label ci, ck;
        cells.cellIJ(ri, ci, ck);

        for (label kk = max(ck - 1, 0); kk <= min(ck + 1, nz - 1); ++kk)
        {
            for (label ii = max(ci - 1, 0); ii <= min(ci + 1, nx - 1); ++ii)
            {
                const label c = ii + nx*kk;
                for (label s = cells.cellStart(c); s < cells.cellStart(c+1); ++s)
                {
                    const label j = sorted[s];
                    if (j == i) continue;

                    const bool mirror = (j >= nFluid_);
                    const vector rij =
                        ri - (mirror ? rMirror[j - nFluid_] : rFluid[j]);
                    const scalar r2 = magSqr(rij);

                    if (r2 >= support2) continue;

                    if
                    (
                        mirror
                     && !mirrorParticles::visible
                        (
                            walls,
                            element[j - nFluid_],
                            ri
                        )
                    )
                    {
                        continue;
                    }

                    f(j, rij, r2);
                }
            }
        }
    };

    // Pass 1: count
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        label n = 0;
        visit(i, [&n](label, const vector&, scalar){ ++n; });
        offset_[i + 1] = n;
    }

    offset_[0] = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        offset_[i + 1] += offset_[i];
    }

    const label nPairs = offset_[nFluid_];
    j_.setSize(nPairs);
    rij_.setSize(nPairs);
    W_.setSize(nPairs);
    gradW_.setSize(nPairs);

    // Pass 2: fill, with the kernel evaluated once per pair
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        label pairI = offset_[i];
        visit
        (
            i,
            [&](const label j, const vector& rij, const scalar r2)
            {
                const scalar r = std::sqrt(r2);
                j_[pairI] = j;
                rij_[pairI] = rij;
                // A mirror's volume weight scales its kernel values
                const scalar w = (j < nFluid_) ? 1 : weight[j - nFluid_];
                W_[pairI] = w*kernel.W(r);
                gradW_[pairI] = w*kernel.gradW(rij, r);
                ++pairI;
            }
        );
    }
}


// ************************************************************************* //
