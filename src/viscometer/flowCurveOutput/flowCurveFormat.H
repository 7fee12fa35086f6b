/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer::flowCurveFormat

Description
    The number and column formats of the flow-curve tables and logs
    (flowCurveOutput).

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_flowCurveFormat_H
#define slurry_viscometer_flowCurveFormat_H

#include <iomanip>
#include <sstream>
#include <string>

namespace Foam
{
namespace slurry
{
namespace viscometer
{
namespace flowCurveFormat
{

//- A number with 10 significant digits
inline std::string num(const double v, const int digits = 10)
{
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}


//- s left-aligned in a field of the given width
inline std::string pad(const std::string& s, const std::size_t width)
{
    return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}


//- A relative error (a fraction) in percent
inline std::string percent(const double fraction)
{
    return num(100*fraction, 6) + " %";
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowCurveFormat
} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif
// ************************************************************************* //
