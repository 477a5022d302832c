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

#include "ppeSystemWriter.H"
#include "ppeAssembler.H"
#include "Time.H"
#include "OSspecific.H"
#include <algorithm>
#include <cstdint>
#include <fstream>

// * * * * * * * * * * * * * * * * Constructor  * * * * * * * * * * * * * * //

Foam::ppeSystemWriter::ppeSystemWriter(const dictionary& pDict)
:
    solves_(pDict.getOrDefault<labelList>("writeSystems", labelList()))
{
    for (const label k : solves_)
    {
        if (k < 1)
        {
            FatalIOErrorInFunction(pDict)
                << "writeSystems: solve " << k << " is not a solve number"
                << " (solves are counted from 1)" << exit(FatalIOError);
        }
    }
    std::sort(solves_.begin(), solves_.end());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::ppeSystemWriter::wanted(const label k) const
{
    return std::binary_search(solves_.begin(), solves_.end(), k);
}


Foam::fileName Foam::ppeSystemWriter::file
(
    const Time& runTime,
    const label k
) const
{
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/"ppeSystem"/runTime.timeName()
    );
    mkDir(dir);
    return dir/("ppeSystem_" + Foam::name(k) + ".bin");
}


void Foam::ppeSystemWriter::write(const fileName& file, const ppeAssembler& A)
{
    const label n = A.nRows();
    const label nnz = A.nNonZeros();

    std::ofstream os(file, std::ios::binary);
    auto put = [&os](const void* data, const size_t bytes)
    {
        os.write(static_cast<const char*>(data), std::streamsize(bytes));
    };
    const int32_t sizes[2] = {int32_t(n), int32_t(nnz)};
    static_assert(sizeof(label) == 4, "the file stores int32 indices");
    put("ISPHPPE1", 8);
    put(sizes, sizeof sizes);
    put(A.outer().cdata(), sizeof(label)*(n + 1));
    put(A.inner().cdata(), sizeof(label)*nnz);
    put(A.values().cdata(), sizeof(scalar)*nnz);
    put(A.rhs().cdata(), sizeof(scalar)*n);
    put(A.x0().cdata(), sizeof(scalar)*n);
    if (!os)
    {
        FatalErrorInFunction
            << "cannot write " << file << exit(FatalError);
    }
}


// ************************************************************************* //
