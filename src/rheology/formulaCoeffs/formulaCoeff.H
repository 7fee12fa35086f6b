/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::formulaCoeff

Description
    One coefficient of a formula's plain coefficient struct, as the
    dictionary sees it: its keyword, the struct member it fills, the range
    it must lie in, what it is (for error messages), its unit (for the
    printed set-up) and, if optional, its default.  Plain C++ (no OpenFOAM
    types), so that a formula header can list its own entries; the rheology
    and drag shells read and print them with formulaCoeffsIO.H.

    Ranges:
        positive     > 0
        nonNegative  >= 0
        fraction     in (0, 1]

    notAbove names an entry listed earlier whose value this one must not
    exceed (e.g. muInf <= mu0).

SourceFiles
    formulaCoeff.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_formulaCoeff_H
#define slurry_formulaCoeff_H

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace Foam
{
namespace slurry
{

//- The range a coefficient must lie in
enum class coeffRange
{
    positive,
    nonNegative,
    fraction
};


/*---------------------------------------------------------------------------*\
                        Struct formulaCoeff Declaration
\*---------------------------------------------------------------------------*/

template<class Coeffs>
struct formulaCoeff
{
    //- The coefficient struct
    typedef Coeffs coeffsType;

    //- Dictionary keyword
    const char* key;

    //- The member of Coeffs it sets
    double Coeffs::* member;

    //- The range it must lie in
    coeffRange range;

    //- What it is, with its unit, e.g. "yield stress [Pa]"
    const char* what;

    //- Its unit as printed, e.g. "[Pa]"
    const char* unit;

    //- Keyword of an earlier entry it must not exceed (nullptr: none)
    const char* notAbove = nullptr;

    //- Default if the entry is optional (NaN: required)
    double deflt = std::numeric_limits<double>::quiet_NaN();

    //- Whether the entry may be left out
    bool optional() const
    {
        return !std::isnan(deflt);
    }
};


//- The N coefficient entries of a formula
template<class Coeffs, std::size_t N>
using formulaCoeffs = std::array<formulaCoeff<Coeffs>, N>;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
