/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::sphFormat

Description
    A point as "(x y z)" for the messages of the SPH model.

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphFormat_H
#define slurry_sphFormat_H

#include "particleField.H"

#include <sstream>
#include <string>

namespace Foam
{
namespace slurry
{
namespace sphFormat
{

inline std::string str(const vec3& v)
{
    std::ostringstream os;
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}

} // End namespace sphFormat
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
