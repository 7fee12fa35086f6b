/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::surfaceContact

Description
    The contact of a sphere with a feature of a wall's surface: the
    feature touched (a face, an edge, a vertex, as the wall numbers them),
    the closest point of the surface to the centre, the unit normal from
    that point to the centre and the distance between them.  A sphere of
    radius R touches when the distance is below R; the overlap is R minus
    the distance.

\*---------------------------------------------------------------------------*/

#ifndef slurry_surfaceContact_H
#define slurry_surfaceContact_H

#include "particleField.H"

#include <cstdint>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Struct surfaceContact Declaration
\*---------------------------------------------------------------------------*/

struct surfaceContact
{
    std::int64_t feature = 0;       //!< key of the feature touched
    vec3 point = vec3::Zero();      //!< closest point on the surface
    vec3 normal = vec3::UnitZ();    //!< unit, from the surface to the centre
    double distance = 0;            //!< centre to point
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
