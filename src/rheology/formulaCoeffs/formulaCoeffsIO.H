/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Reading and printing the coefficients a formula lists as formulaCoeff
    entries, shared by the rheology and drag shells:

      - coeffKeys: the keywords, in the formula's order (the valid entries
        of its '<model>Coeffs' dictionary);
      - readCoeffs: every entry read and range-checked in that order (a
        message names the entry, the dictionary and the expected range);
        optional entries left out take their defaults;
      - writeCoeffs / writeCoeff: one line per coefficient, its unit, and
        "(default)" where the default was taken.

SourceFiles
    formulaCoeffsIO.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_formulaCoeffsIO_H
#define slurry_formulaCoeffsIO_H

#include "formulaCoeff.H"
#include "dictionary.H"
#include "wordList.H"
#include "Ostream.H"
#include "error.H"

#include <array>
#include <cstddef>
#include <cstring>
#include <string>

namespace Foam
{
namespace slurry
{

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Print one coefficient: name, value ("none" if infinite), unit and a
//  "(default)" marker
void writeCoeff
(
    Ostream& os,
    const char* key,
    const double value,
    const char* unit,
    const bool isDefault = false
);

//- Read the entry key of dict, checked against range; deflt if the entry
//  is absent and deflt is not NaN
double readCoeff
(
    const dictionary& dict,
    const char* key,
    const coeffRange range,
    const char* what,
    const double deflt
);

//- The description what without its trailing " unit", e.g. "yield stress"
std::string withoutUnit(const char* what, const char* unit);


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- Stop if the value of entry e in c exceeds that of entry bound
template<class Coeffs>
inline void checkNotAbove
(
    const dictionary& dict,
    const formulaCoeff<Coeffs>& e,
    const formulaCoeff<Coeffs>& bound,
    const Coeffs& c
)
{
    if (c.*e.member > c.*bound.member)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << e.key << "' in dictionary " << dict.name()
            << " is " << c.*e.member << ": the "
            << withoutUnit(e.what, e.unit).c_str() << " must not exceed the "
            << withoutUnit(bound.what, bound.unit).c_str() << " '"
            << bound.key << "' (" << c.*bound.member << ")" << nl
            << exit(FatalIOError);
    }
}


//- The keywords of the entries, in order
template<class Coeffs, std::size_t N>
inline wordList coeffKeys(const std::array<formulaCoeff<Coeffs>, N>& entries)
{
    wordList keys(static_cast<label>(N));
    for (std::size_t i = 0; i < N; ++i)
    {
        keys[i] = entries[i].key;
    }
    return keys;
}


//- Read every entry into c; isDefault[i]: entry i was absent, its default
//  taken
template<class Coeffs, std::size_t N>
inline void readCoeffs
(
    const dictionary& dict,
    const std::array<formulaCoeff<Coeffs>, N>& entries,
    Coeffs& c,
    std::array<bool, N>& isDefault
)
{
    for (std::size_t i = 0; i < N; ++i)
    {
        const formulaCoeff<Coeffs>& e = entries[i];
        isDefault[i] =
            e.optional() && !dict.found(e.key, keyType::LITERAL);
        c.*e.member = readCoeff(dict, e.key, e.range, e.what, e.deflt);

        for (std::size_t j = 0; e.notAbove && j < i; ++j)
        {
            if (std::strcmp(entries[j].key, e.notAbove) == 0)
            {
                checkNotAbove(dict, e, entries[j], c);
            }
        }
    }
}


//- Print every coefficient of c
template<class Coeffs, std::size_t N>
inline void writeCoeffs
(
    Ostream& os,
    const std::array<formulaCoeff<Coeffs>, N>& entries,
    const Coeffs& c,
    const std::array<bool, N>& isDefault
)
{
    for (std::size_t i = 0; i < N; ++i)
    {
        writeCoeff
        (
            os, entries[i].key, c.*entries[i].member, entries[i].unit,
            isDefault[i]
        );
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
