/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::input

Description
    Reading dictionary entries so that bad input stops before any work with
    a message naming the file, the entry and what was expected.

    OpenFOAM reports a missing entry itself (with the dictionary's file and
    scope); these helpers add what OpenFOAM leaves silent:
      - checkEntries: an entry that is not one of the valid ones (a typo
        such as 'densty' would otherwise be ignored and a default used);
        the message lists the valid entries.
      - readPositive / readNonNegative / readInRange: a number outside its
        physical range, with the quantity and unit in the message.
    Every effective value, defaults included, can be logged by the caller.

SourceFiles
    inputChecks.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_inputChecks_H
#define slurry_inputChecks_H

#include "dictionary.H"
#include "wordList.H"
#include "vector.H"

namespace Foam
{
namespace slurry
{
namespace input
{

//- Stop if dict holds an entry whose keyword is not in valid.  Keywords of
//  the form '<model>Coeffs' for models not selected are allowed through
//  allowCoeffs (true: any *Coeffs sub-dictionary is accepted).
void checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    bool allowCoeffs = false
);

//- Required scalar > 0; 'what' describes it, e.g. "density [kg/m^3]"
scalar readPositive
(
    const dictionary& dict,
    const word& key,
    const char* what
);

//- Optional scalar > 0 with a default
scalar readPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const char* what
);

//- Required scalar >= 0
scalar readNonNegative
(
    const dictionary& dict,
    const word& key,
    const char* what
);

//- Required scalar in [lo, hi]
scalar readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const scalar hi,
    const char* what
);

//- Optional scalar in [lo, hi] with a default
scalar readInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const scalar hi,
    const scalar deflt,
    const char* what
);

//- Required label >= lo
label readLabelAtLeast
(
    const dictionary& dict,
    const word& key,
    const label lo,
    const char* what
);

//- Required word that must be one of the valid ones
word readChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& valid
);

//- Required vector with finite components
vector readVector
(
    const dictionary& dict,
    const word& key,
    const char* what
);

//- Required sub-dictionary (message names the parent file)
const dictionary& subDict(const dictionary& dict, const word& key);

//- Optional sub-dictionary: null when absent, an error when the entry is
//  there but not a dictionary
const dictionary* optionalSubDict(const dictionary& dict, const word& key);

} // End namespace input
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
