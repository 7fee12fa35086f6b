/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The small records of the dem particle model: the load of the particles
    on a wall, the fields of a fluid coupling on the set, a wall near a
    particle, the force and torque sums of a particle and what a listed
    pair keeps between the builds of the pair list.

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_demRecords_H
#define slurry_granular_demRecords_H

#include "particleField.H"

#include <cstdint>

namespace Foam
{
namespace slurry
{
namespace granular
{

//- Load of the particles on one wall (sums over DEM steps)
struct wallLoad
{
    vec3 force = vec3::Zero();
    vec3 torque = vec3::Zero();
    double nContacts = 0;
};

//- Fields of a fluid coupling on the set (null: absent): a force
//  held over the step ('fluidForce' [N]: pressure gradient), and a
//  drag beta (u_f - v) with beta ('dragCoefficient' [kg/s]) and u_f
//  ('fluidVelocity' [m/s]) held, evaluated with the particle's
//  velocity at every DEM step; the impulse of these fluid forces in
//  the solver step, over its length, goes to 'dragForce' [N] for the
//  fluid's reaction; 'fluidForceLast' keeps the fluid force of the
//  last DEM step (its second half-kick falls in the next step)
struct fluidLoad
{
    const vec3* held = nullptr;
    const double* beta = nullptr;
    const vec3* fluidVelocity = nullptr;
    vec3* meanDrag = nullptr;
    vec3* last = nullptr;

    //- Semi-implicit exchange: the local mass ratio of solids to
    //  liquid M and the velocities at the solver step's start (null:
    //  the liquid's velocity held)
    const double* loading = nullptr;
    const vec3* startVelocity = nullptr;

    //- The fluid force on particle i at the velocity vi (beta set):
    //  the drag with the semi-implicit exchange and the held force
    vec3 force(const std::size_t i, const vec3& vi) const
    {
        vec3 f = beta[i]*(fluidVelocity[i] - vi);
        if (loading)
        {
            f -= (beta[i]*loading[i])*(vi - startVelocity[i]);
        }
        if (held)
        {
            f += held[i];
        }
        return f;
    }
};

//- A wall (or one triangle of it) near a particle
struct wallCandidate
{
    std::int32_t wall;
    std::int32_t triangle;      //!< -1 for a plane or cylinder
};

//- Force and torque sums of a particle
struct bodyLoad
{
    vec3 F;
    vec3 T;
};

//- What a listed pair needs that does not change between builds
//  (compact: the pair sweep streams it)
struct pairStatic
{
    float gap;                  //!< |x_i - x_j| - R_i - R_j at the
                                //   build, rounded down [m]
    std::uint32_t coeffs;       //!< index into the pair constants
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
