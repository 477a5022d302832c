/*---------------------------------------------------------------------------*\
  libISPH: incompressible SPH for landslide-generated waves (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    This file is part of libISPH.

    libISPH is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.

    libISPH is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    (the file LICENSE) for more details.
\*---------------------------------------------------------------------------*/

#include "surfaceWallContact.H"
#include "freeSurfaceDetector.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::surfaceWallContact::apply
(
    const scalar d0,
    const wallGeometry& walls,
    const labelUList& surface,
    UList<vector>& r,
    UList<vector>& U
)
{
    const UList<wallGeometry::segment>& segs = walls.segments();
    const scalar contact = 0.5*d0;
    const label n = r.size();

    label nContact = 0;

    #pragma omp parallel for schedule(static) reduction(+:nContact)
    for (label i = 0; i < n; ++i)
    {
        if (surface[i] != freeSurfaceDetector::sparse)
        {
            continue;
        }
        bool touched = false;
        for (const wallGeometry::segment& s : segs)
        {
            if (wallGeometry::shrunk(s))
            {
                continue;
            }
            const scalar d = wallGeometry::distance(s, r[i]);
            if (d < 0 || d >= contact)
            {
                continue;
            }
            const scalar ft = wallGeometry::foot(s, r[i]);
            if (ft < 0 || ft > s.length)
            {
                continue;
            }
            const scalar un = ((U[i] - s.Uwall) & s.n);
            if (un < 0)
            {
                U[i] -= un*s.n;
            }
            // Back to the lattice distance
            r[i] += (contact - d)*s.n;
            touched = true;
        }
        if (touched)
        {
            ++nContact;
        }
    }

    return nContact;
}


// ************************************************************************* //
