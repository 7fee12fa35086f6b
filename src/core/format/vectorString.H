/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::slurry::vectorString

Description
    A point or vector as "(x y z)" to a given number of significant digits
    (the stream default, 6, unless told), for messages and logs.

SourceFiles
    vectorString.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_vectorString_H
#define slurry_vectorString_H

#include "particleField.H"

#include <sstream>
#include <string>

namespace Foam
{
namespace slurry
{

inline std::string vectorString(const vec3& v, const int digits = 6)
{
    std::ostringstream os;
    os.precision(digits);
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}


} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
