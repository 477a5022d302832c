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
\*---------------------------------------------------------------------------*/

#include "subDictionaries.H"
#include "OStringStream.H"
#include "ITstream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// A primitive entry where a dictionary belongs: the file, the line, the
// value found
void notADictionary
(
    const Foam::dictionary& dict,
    const Foam::entry& e
)
{
    using namespace Foam;
    OStringStream value;
    const ITstream& tokens = e.stream();
    forAll(tokens, i)
    {
        value << (i ? " " : "") << tokens[i];
    }
    FatalIOErrorInFunction(dict)
        << "Entry '" << e.keyword() << "' at line " << e.startLineNumber()
        << " is '" << e.keyword() << ' ' << value.str().c_str()
        << ";', a word or value where a dictionary belongs: write it as "
        << e.keyword() << " { ... }" << exit(FatalIOError);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

const Foam::dictionary& Foam::requiredSubDict
(
    const dictionary& dict,
    const word& key
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary '" << key << " { ... }' is missing"
            << exit(FatalIOError);
    }
    if (!e->isDict())
    {
        notADictionary(dict, *e);
    }
    return e->dict();
}


Foam::dictionary Foam::optionalSubDict
(
    const dictionary& dict,
    const word& key
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (e && !e->isDict())
    {
        notADictionary(dict, *e);
    }
    return dict.subOrEmptyDict(key);
}


// ************************************************************************* //
