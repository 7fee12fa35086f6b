/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The pressure-gradient (generalised buoyancy) force on a particle of the
    unresolved coupling, as inline functions (no OpenFOAM types):
    \f[
        \mathbf{F}_p = -V_p \nabla p
    \f]
    with V_p the particle volume [m^3] and grad(p) the fluid pressure
    gradient at the particle [Pa/m], p including its hydrostatic part.

    Conventions (the integrating code must keep to one of them):
      - With F_p a particle must NOT also get an Archimedes force
        -rhoF V_p g: in a fluid at rest grad(p) = rhoF g, so F_p is
        exactly Archimedes' buoyancy; adding both counts it twice.
      - In a suspension whose pressure gradient carries the mixture weight
        (settling under a closed bottom: grad(p) = rho_mix g with
        rho_mix = eps rhoF + (1 - eps) rhoP), F_p + m g = -eps V_p
        (rhoP - rhoF) g: the steady drag balances eps times the buoyant
        weight (validation.md 5; settlingVelocity.H, 'mixture').
      - Momentum exchange.  If the averaged fluid equation has the
        -eps grad(p) term (model A / set II of Zhou et al. 2010), the fluid
        receives minus the DRAG only (spread with fluidFractionSweeps.H):
        the pressure part is already shared through eps grad(p).  If it
        has -grad(p), the fluid must receive -(F_d + F_p).

    Reference:
    \verbatim
        Zhou, Z. Y., Kuang, S. B., Chu, K. W., & Yu, A. B. (2010). Discrete
        particle simulation of particle-fluid flow: model formulations and
        their applicability. J. Fluid Mech. 661, 482-510.
    \endverbatim

SourceFiles
    pressureGradientForce.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_pressureGradientForce_H
#define slurry_pressureGradientForce_H

#include "particleField.H"

#include <cstddef>

namespace Foam
{
namespace slurry
{

//- Pressure-gradient force -V_p grad(p) [N] on one particle
inline vec3 pressureGradientForce(const double Vp, const vec3& gradP)
{
    return -Vp*gradP;
}


//- F[i] = -Vp[i] gradP[i] for i < n (OpenMP)
inline void pressureGradientForceSweep
(
    const std::size_t n,
    const double* Vp,
    const vec3* gradP,
    vec3* F
)
{
    #pragma omp parallel for schedule(static) if (n > parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        F[i] = -Vp[i]*gradP[i];
    }
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
