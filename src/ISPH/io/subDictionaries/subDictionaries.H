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
-------------------------------------------------------------------------------
Function
    Foam::requiredSubDict, Foam::optionalSubDict

Description
    Sub-dictionaries of the case's dictionaries that refuse a word where a
    dictionary belongs.  OpenFOAM's subDict aborts (exit 134, no file or
    line) on `p BiCGStabILU;`, and subOrEmptyDict only warns on
    `kernel WendlandC2;` and goes on with the defaults: both read as
    another case than the one written.  Here either is a FatalIOError that
    names the file, the entry and its line.

    requiredSubDict: the sub-dictionary; missing is an error.
    optionalSubDict: a copy of it, or an empty one (scoped with the entry's
    name, so that errors in it name the file) where it is absent.

SourceFiles
    subDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef subDictionaries_H
#define subDictionaries_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The sub-dictionary key of dict; FatalIOError when it is missing or is
//  not a dictionary
const dictionary& requiredSubDict(const dictionary& dict, const word& key);

//- The sub-dictionary key of dict, or an empty one; FatalIOError when the
//  entry is there but is not a dictionary
dictionary optionalSubDict(const dictionary& dict, const word& key);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
