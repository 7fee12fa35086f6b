/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Density diffusion of the continuity equation (Molteni & Colagrossi
    2009, 'densityDiffusion delta', see sph.H), for one pair a-b:
    \f[
        \Delta \dot\rho_a = -2\delta h c_0 V_b (\rho_b - \rho_a)
            \frac{-r_{ab}\cdot\nabla_a W_{ab}}{r_{ab}^2 + \eta^2}
    \f]
    written with \f$ \nabla_a W_{ab} = F r_{ab} \f$; the same inline
    function serves the vector loop over the fluid neighbours and the
    scalar loop of the coupled liquid (which passes the difference of the
    liquid's own densities).

    Reference:
        Molteni, D., & Colagrossi, A. (2009). A simple procedure to improve
        the pressure evaluation in hydrodynamic context using the SPH.
        Comput. Phys. Commun. 180, 861-872.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_densityDiffusion_H
#define slurry_densityDiffusion_H

namespace Foam
{
namespace slurry
{

//- The decrement of drho_a/dt of a pair: diffusion = 2 delta h c0,
//  mOverRhoB = V_b, dRho = rho_b - rho_a
inline double densityDiffusionTerm
(
    const double diffusion,
    const double mOverRhoB,
    const double dRho,
    const double F,
    const double r2,
    const double eta2
)
{
    return diffusion*mOverRhoB*dRho*F*r2/(r2 + eta2);
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
