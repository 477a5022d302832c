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

#include "particleSink.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::particleSink::apply
(
    const wallGeometry& walls,
    const scalar support,
    particleSystem& particles
)
{
    const boundBox& bb = walls.bounds();
    if (walls.segments().empty() || !bb.valid())
    {
        return 0;
    }
    const scalar xMin = bb.min().x() - support;
    const scalar xMax = bb.max().x() + support;
    const scalar zMin = bb.min().z() - support;
    const scalar zMax = bb.max().z() + max(bb.span().z(), support);

    const vectorField& r = particles.position();
    const label n = r.size();
    drop_.setSize(n);
    label nDrop = 0;

    #pragma omp parallel for schedule(static) reduction(+:nDrop)
    for (label i = 0; i < n; ++i)
    {
        const bool out =
            r[i].x() < xMin || r[i].x() > xMax
         || r[i].z() < zMin || r[i].z() > zMax
         || !std::isfinite(r[i].x()) || !std::isfinite(r[i].z());
        drop_[i] = out;
        nDrop += out;
    }

    if (nDrop)
    {
        particles.remove(drop_);
        nRemoved_ += nDrop;
        Info<< "Sink: " << nDrop << " particle(s) left the domain and were"
            << " removed (" << nRemoved_ << " so far, "
            << nRemoved_*particles.volume() << " m2 of water per metre)"
            << endl;
    }

    return nDrop;
}


// ************************************************************************* //
