/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscousTerms::monaghanCleary

Description
    The harmonic-mean viscous term of Monaghan & Cleary (the paper's form,
    'viscousTerm monaghanCleary;'), for one pair a-b:
    \f[
        a_{visc} = m_b \xi \frac{4\mu_a\mu_b}{\rho_a\rho_b(\mu_a+\mu_b)}
            \frac{v_{ab}\cdot r_{ab}}{r_{ab}^2+\eta^2}\nabla_a W_{ab}
          = c\,\nabla_a W_{ab}
    \f]
    with \f$ \xi = d + 2 \f$ in the continuum limit (see sph.H).  The
    same inline functions serve the vector loop over the fluid neighbours
    and the scalar loop over the dummies (and the coupled liquid), so the
    pair physics is written once.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscousTerms_monaghanCleary_H
#define slurry_viscousTerms_monaghanCleary_H

#include "particleField.H"

namespace Foam
{
namespace slurry
{
namespace viscousTerms
{

/*---------------------------------------------------------------------------*\
                       Class monaghanCleary Declaration
\*---------------------------------------------------------------------------*/

struct monaghanCleary
{
    //- Its compressive modes diffuse at 3 nu (the sum acts as
    //  nu [lap v + 2 grad div v]): the viscous time step is 3 times shorter
    static constexpr double modeFactor = 3;

    //- The acceleration is along r_ab, linear in v_ab.r_ab (c F r_ab):
    //  implicitViscousTerm
    static constexpr bool projected = true;

    //- The pair coefficient c of a_visc = c grad W, from the viscosities,
    //  m_b/rho_b, 1/rho_a, F (grad W = F r_ab), v_ab.r_ab and r_ab^2
    static inline double coefficient
    (
        const double xi,
        const double muA,
        const double muB,
        const double mOverRhoB,
        const double invRhoA,
        const double,
        const double vDotR,
        const double r2,
        const double eta2
    )
    {
        const double muSum = muA + muB;
        const double muHarm = muSum > 0 ? 4*muA*muB/muSum : 0;
        return xi*muHarm*mOverRhoB*invRhoA*vDotR/(r2 + eta2);
    }

    //- The viscous acceleration of a by its coefficient
    static inline vec3 acceleration
    (
        const double c,
        const vec3& gradW,
        const vec3&
    )
    {
        return c*gradW;
    }

    //- Add the pressure (coefficient sP of grad W) and viscous parts of a
    //  pair to the acceleration components (the vector loop)
    static inline void accumulate
    (
        const double sP,
        const double c,
        const double gx, const double gy, const double gz,
        const double, const double, const double,
        double& ax, double& ay, double& az
    )
    {
        const double s = sP + c;
        ax += s*gx;
        ay += s*gy;
        az += s*gz;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscousTerms
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
