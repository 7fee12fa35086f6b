/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "formulaCoeffsIO.H"
#include "inputChecks.H"
#include "IOstreams.H"

#include <cmath>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::slurry::writeCoeff
(
    Ostream& os,
    const char* key,
    const double value,
    const char* unit,
    const bool isDefault
)
{
    const std::size_t width = 16;
    const std::size_t len = std::strlen(key);
    const std::string pad(len < width ? width - len : 1, ' ');

    os  << "    " << key << pad.c_str();
    if (std::isinf(value))
    {
        os  << "none";
    }
    else
    {
        os  << value;
    }
    os  << ' ' << unit;
    if (isDefault)
    {
        os  << " (default)";
    }
    os  << nl;
}


double Foam::slurry::readCoeff
(
    const dictionary& dict,
    const char* key,
    const coeffRange range,
    const char* what,
    const double deflt
)
{
    if (!std::isnan(deflt) && !dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }

    switch (range)
    {
        case coeffRange::positive:
        {
            return input::readPositive(dict, key, what);
        }
        case coeffRange::nonNegative:
        {
            return input::readNonNegative(dict, key, what);
        }
        case coeffRange::fraction:
        {
            const double v = input::readInRange(dict, key, 0, 1, what);
            if (!(v > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry '" << key << "' in dictionary " << dict.name()
                    << " is 0: the " << what << " must be in (0, 1]" << nl
                    << exit(FatalIOError);
            }
            return v;
        }
    }
    return deflt;
}


std::string Foam::slurry::withoutUnit(const char* what, const char* unit)
{
    const std::string w(what);
    const std::string suffix = std::string(" ") + unit;
    if
    (
        w.size() >= suffix.size()
     && w.compare(w.size() - suffix.size(), suffix.size(), suffix) == 0
    )
    {
        return w.substr(0, w.size() - suffix.size());
    }
    return w;
}


// ************************************************************************* //
