/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The data of the SPH force pass, bundled as arrays and constants:
      - forceConstants: what every pair uses (gravity and body force, the
        eta^2 of the viscous sums, xi, the diffusion coefficient, the
        wall velocity, the form of the pressure term);
      - forceFields: the pressure-like fields of the fluid (with images)
        and the dummies, and what the dummies take from the walls;
      - fluidRow: the fluid neighbours of one particle within the support,
        as structure of arrays for the vector loop;
      - pairParticle: what a pair takes of the particle a it sums into;
      - pressureCoefficient, volumePressureCoefficient: the pressure term
        of a pair, c_P grad W.

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphForceFields_H
#define slurry_sphForceFields_H

#include "particleField.H"

#include <cstdint>

namespace Foam
{
namespace slurry
{

struct forceConstants
{
    //- Gravity plus body force (per unit mass)
    vec3 g;

    //- eta^2 = 0.01 h^2 of the viscous and diffusion sums
    double eta2;

    //- Prefactor of the viscous sum
    double xi;

    //- 2 delta h c0 (0: no density diffusion)
    double diffusion;

    //- Morris's wall velocity (else Adami's), its cap and the least
    //  distance of a fluid particle to the wall
    bool morrisWall;
    double betaMax;
    double minWallDistance;

    //- Squared support
    double rc2;

    //- Coupled: the volume form of the pressure term, (p_a + p_b)/(rho_a
    //  rho_b), and the diffusion of the liquid's own density
    bool volumeForm;
};


struct forceFields
{
    //- Pressure and viscosity of the fluid with its images
    const double* P;
    const double* mu;

    //- p/rho^2 and m/rho of [fluid | fluid images | dummies]
    const double* pOverRho2;
    const double* mOverRho;

    //- Fluid fraction (coupled) or null
    const double* eps;

    //- The dummies' viscosity [w*nF + a] or null (that of a)
    const double* muWall;

    //- Torque centre of each wall
    const vec3* centres;

    //- The suspension's share of each fluid particle's viscosity
    //  (mixtureViscosity) or null
    const double* suspensionShare;
};


struct fluidRow
{
    std::size_t n;
    const std::uint32_t* b;
    const double* dx;
    const double* dy;
    const double* dz;
    const double* r2;
};


struct pairParticle
{
    vec3 v;
    double rho;
    double invRho;
    double pOverRho2;
    double mu;
};


//- Pressure term c_P of a pair, a_P = c_P grad W: -m_b (p_a/rho_a^2 +
//  p_b/rho_b^2)
inline double pressureCoefficient
(
    const double mB,
    const double pOverRho2A,
    const double pOverRho2B
)
{
    return -mB*(pOverRho2A + pOverRho2B);
}


//- Volume form of the pressure term (coupled): -V_b (p_a + p_b)/rho_a
inline double volumePressureCoefficient
(
    const double mOverRhoB,
    const double pA,
    const double pB,
    const double invRhoA
)
{
    return -mOverRhoB*(pA + pB)*invRhoA;
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
