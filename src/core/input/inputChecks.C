/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "inputChecks.H"
#include "error.H"
#include "IOstreams.H"
#include "FlatOutput.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::entry& findEntry
(
    const Foam::dictionary& dict,
    const Foam::word& key
)
{
    const Foam::entry* e = dict.findEntry(key, Foam::keyType::LITERAL);
    if (!e)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << key << "' in dictionary "
            << dict.name() << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }
    return *e;
}


Foam::scalar readEntryScalar(const Foam::dictionary& dict, const Foam::word& key)
{
    findEntry(dict, key);
    return dict.get<Foam::scalar>(key, Foam::keyType::LITERAL);
}


[[noreturn]] void outOfRange
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar value,
    const char* expected,
    const char* what
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in dictionary " << dict.name()
        << " is " << value << ": the " << what << " must be " << expected
        << Foam::nl << Foam::exit(Foam::FatalIOError);
    std::abort();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::slurry::input::checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    bool allowCoeffs
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (valid.found(key))
        {
            continue;
        }
        if (allowCoeffs && e.isDict() && key.ends_with("Coeffs"))
        {
            continue;
        }
        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' in dictionary " << dict.name()
            << nl << "Valid entries are: " << flatOutput(valid) << nl
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::slurry::input::readPositive
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    const scalar v = readEntryScalar(dict, key);
    if (!(v > 0) || !std::isfinite(v))
    {
        outOfRange(dict, key, v, "> 0", what);
    }
    return v;
}


Foam::scalar Foam::slurry::input::readPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const char* what
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return readPositive(dict, key, what);
}


Foam::scalar Foam::slurry::input::readNonNegative
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    const scalar v = readEntryScalar(dict, key);
    if (!(v >= 0) || !std::isfinite(v))
    {
        outOfRange(dict, key, v, ">= 0", what);
    }
    return v;
}


Foam::scalar Foam::slurry::input::readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const scalar hi,
    const char* what
)
{
    const scalar v = readEntryScalar(dict, key);
    if (!(v >= lo && v <= hi))
    {
        const std::string range =
            "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        outOfRange(dict, key, v, range.c_str(), what);
    }
    return v;
}


Foam::scalar Foam::slurry::input::readInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const scalar hi,
    const scalar deflt,
    const char* what
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return readInRange(dict, key, lo, hi, what);
}


Foam::label Foam::slurry::input::readLabelAtLeast
(
    const dictionary& dict,
    const word& key,
    const label lo,
    const char* what
)
{
    findEntry(dict, key);
    const label v = dict.get<label>(key, keyType::LITERAL);
    if (v < lo)
    {
        const std::string expected = ">= " + std::to_string(lo);
        outOfRange(dict, key, v, expected.c_str(), what);
    }
    return v;
}


Foam::word Foam::slurry::input::readChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& valid
)
{
    findEntry(dict, key);
    const word w = dict.get<word>(key, keyType::LITERAL);
    if (!valid.found(w))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is '" << w << "'" << nl
            << "Valid choices are: " << flatOutput(valid) << nl
            << exit(FatalIOError);
    }
    return w;
}


Foam::vector Foam::slurry::input::readVector
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    findEntry(dict, key);
    const vector v = dict.get<vector>(key, keyType::LITERAL);
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (!std::isfinite(v[i]))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in dictionary " << dict.name()
                << " has a non-finite component: the " << what
                << " must be finite" << nl << exit(FatalIOError);
        }
    }
    return v;
}


const Foam::dictionary& Foam::slurry::input::subDict
(
    const dictionary& dict,
    const word& key
)
{
    const dictionary* d = dict.findDict(key, keyType::LITERAL);
    if (!d)
    {
        FatalIOErrorInFunction(dict)
            << (dict.found(key, keyType::LITERAL) ? "Entry" : "Missing sub-dictionary")
            << " '" << key << "' in dictionary " << dict.name()
            << (dict.found(key, keyType::LITERAL) ? " is not a sub-dictionary { ... }" : "")
            << nl << exit(FatalIOError);
    }
    return *d;
}


const Foam::dictionary* Foam::slurry::input::optionalSubDict
(
    const dictionary& dict,
    const word& key
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return nullptr;
    }
    return &subDict(dict, key);
}


// ************************************************************************* //
