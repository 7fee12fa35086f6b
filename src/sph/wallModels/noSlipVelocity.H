/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The no-slip velocity a dummy carries for a fluid particle a
    ('wallVelocity', see sph.H): Morris's pairwise linear extrapolation,
    \f$ v_{ab} = \beta (v_a - v_w) \f$ with
    \f$ \beta = \min(\beta_{max}, 1 + d_w/d_a) \f$, d the distances to the
    wall (that of a at least minDistance); or Adami's
    \f$ 2 v_w - \hat v_f \f$, the Shepard average of the fluid, set by
    dummyWalls::extrapolate.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_noSlipVelocity_H
#define slurry_noSlipVelocity_H

#include <algorithm>

namespace Foam
{
namespace slurry
{

//- Distance of a fluid particle to the wall in the extrapolation
inline double extrapolationDistance
(
    const double fluidDistance,
    const double minDistance
)
{
    return std::max(fluidDistance, minDistance);
}


//- Morris's extrapolation factor of the pair of a fluid particle at
//  fluidDistance from the wall and a dummy dummyDepth behind it
inline double morrisBeta
(
    const double fluidDistance,
    const double dummyDepth,
    const double minDistance,
    const double betaMax
)
{
    const double da = extrapolationDistance(fluidDistance, minDistance);
    return std::min(betaMax, 1 + dummyDepth/da);
}


} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
