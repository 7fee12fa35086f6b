/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphPairFields

Description
    The fluid data the SPH pair sweeps read, as arrays over the particles
    of the neighbour search, [fluid | fluid images | dummies | dummy
    images]: positions of all, fluid fields of the fluid and its images
    (a neighbour b below nFluidAll is fluid, the dummy b - nFluidAll
    otherwise).

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphPairFields_H
#define slurry_sphPairFields_H

#include "particleField.H"

namespace Foam
{
namespace slurry
{

struct sphPairFields
{
    //- Fluid particles, and with their images
    std::size_t nFluid;
    std::size_t nFluidAll;

    //- Positions of every particle searched
    const vec3* x;

    //- Velocity, density and mass of the fluid and its images
    const vec3* v;
    const scalar* rho;
    const scalar* m;
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
