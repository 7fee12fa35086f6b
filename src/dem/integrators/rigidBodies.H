/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    Rigid spheres and plane walls, their contact geometry and the
    kick-drift-kick (velocity-Verlet) steps of translation and rotation:
    the pieces from which twoBodySystem (and a DEM particle model) is
    built.  Free of OpenFOAM.

    One step of length \f$\Delta t\f$:
    \f[
        v \mathrel{+}= \tfrac{\Delta t}{2} F/m, \quad
        \omega \mathrel{+}= \tfrac{\Delta t}{2} T/I, \quad
        x \mathrel{+}= \Delta t\, v, \quad
        (F, T) = \text{forces}(x, v, \omega), \quad
        v \mathrel{+}= \tfrac{\Delta t}{2} F/m, \quad
        \omega \mathrel{+}= \tfrac{\Delta t}{2} T/I
    \f]
    The velocity-dependent contact forces (damping, tangential and rolling
    increments) use the half-step velocities, as in LAMMPS' nve/sphere.
    Spheres need no orientation: the contact laws use angular velocities
    only.

    Contact geometry (n from j to i, see contactLaw.H):
      - sphere i - sphere j: \f$ n = (x_i - x_j)/|x_i - x_j| \f$,
        \f$ \delta = R_i + R_j - |x_i - x_j| \f$, contact point in the
        middle of the overlap (levers \f$ R - \delta/2 \f$);
      - sphere i - plane: n = the plane's unit normal (pointing to the side
        of the sphere), \f$ \delta = R - (x_i - p)\cdot n \f$, contact
        point on the plane (lever \f$ R - \delta \f$).

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_rigidBodies_H
#define slurry_granular_rigidBodies_H

#include "contactLaw.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

//- A rigid sphere with its force and torque accumulators
struct rigidSphere
{
    vec3 position = vec3::Zero();
    vec3 velocity = vec3::Zero();
    vec3 angularVelocity = vec3::Zero();
    double radius = 0;
    double mass = 0;
    double momentOfInertia = 0;
    vec3 force = vec3::Zero();
    vec3 torque = vec3::Zero();

    //- A solid sphere of uniform density (I = 2/5 m R^2) at rest
    static rigidSphere solid
    (
        const double radius,
        const double density,
        const vec3& position = vec3::Zero()
    )
    {
        rigidSphere s;
        s.radius = radius;
        s.mass = (4.0/3.0)*demPi*radius*radius*radius*density;
        s.momentOfInertia = 0.4*s.mass*radius*radius;
        s.position = position;
        return s;
    }
};


//- An infinite plane wall (may translate)
struct planeWall
{
    vec3 point = vec3::Zero();
    vec3 normal = vec3::UnitZ();        //!< unit, towards the particles
    vec3 velocity = vec3::Zero();
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

//- Half kick: v += h F/m, omega += h T/I
inline void kick(rigidSphere& b, const double h)
{
    b.velocity += (h/b.mass)*b.force;
    b.angularVelocity += (h/b.momentOfInertia)*b.torque;
}


//- Drift: x += dt v
inline void drift(rigidSphere& b, const double dt)
{
    b.position += dt*b.velocity;
}


//- Kinematics of sphere i against sphere j (overlap may be <= 0)
inline contactKinematics sphereSphereKinematics
(
    const rigidSphere& i,
    const rigidSphere& j
)
{
    const vec3 d = i.position - j.position;
    const double dist = d.norm();
    const vec3 n = dist > 0 ? vec3(d/dist) : vec3(vec3::UnitZ());
    const double overlap = i.radius + j.radius - dist;
    return makeKinematics
    (
        n, overlap,
        i.radius - 0.5*overlap, i.velocity, i.angularVelocity,
        j.radius - 0.5*overlap, j.velocity, j.angularVelocity
    );
}


//- Kinematics of sphere i against a plane (overlap may be <= 0)
inline contactKinematics spherePlaneKinematics
(
    const rigidSphere& i,
    const planeWall& w
)
{
    const vec3& n = w.normal;
    const double dist = (i.position - w.point).dot(n);
    const double overlap = i.radius - dist;
    return makeKinematics
    (
        n, overlap,
        dist, i.velocity, i.angularVelocity,
        0, w.velocity, vec3::Zero()
    );
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
