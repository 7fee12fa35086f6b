/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscousTerms::morris

Description
    The viscous term of Morris, Fox & Zhu (1997) ('viscousTerm morris;'),
    for one pair a-b:
    \f[
        a_{visc} = m_b \xi \frac{\mu_a+\mu_b}{\rho_a\rho_b}
            \frac{r_{ab}\cdot\nabla_a W_{ab}}{r_{ab}^2+\eta^2} v_{ab}
          = c\,v_{ab}
    \f]
    with \f$ \xi = 1 \f$ in the continuum limit (see sph.H).  The same
    inline functions serve the vector loop over the fluid neighbours and
    the scalar loop over the dummies (and the coupled liquid), so the pair
    physics is written once.

    Reference:
        Morris, J. P., Fox, P. J., & Zhu, Y. (1997). Modeling low Reynolds
        number incompressible flows using SPH. J. Comput. Phys. 136,
        214-226.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscousTerms_morris_H
#define slurry_viscousTerms_morris_H

#include "particleField.H"

namespace Foam
{
namespace slurry
{
namespace viscousTerms
{

/*---------------------------------------------------------------------------*\
                           Class morris Declaration
\*---------------------------------------------------------------------------*/

struct morris
{
    //- The viscous time step of the Laplacian
    static constexpr double modeFactor = 1;

    //- The acceleration is c v_ab (not along r_ab): implicitViscousTerm
    static constexpr bool projected = false;

    //- The pair coefficient c of a_visc = c v_ab, from the viscosities,
    //  m_b/rho_b, 1/rho_a, F (grad W = F r_ab), v_ab.r_ab and r_ab^2
    static inline double coefficient
    (
        const double xi,
        const double muA,
        const double muB,
        const double mOverRhoB,
        const double invRhoA,
        const double F,
        const double,
        const double r2,
        const double eta2
    )
    {
        return xi*(muA + muB)*mOverRhoB*invRhoA*F*r2/(r2 + eta2);
    }

    //- The viscous acceleration of a by its coefficient
    static inline vec3 acceleration
    (
        const double c,
        const vec3&,
        const vec3& vAB
    )
    {
        return c*vAB;
    }

    //- Add the pressure (coefficient sP of grad W) and viscous parts of a
    //  pair to the acceleration components (the vector loop)
    static inline void accumulate
    (
        const double sP,
        const double c,
        const double gx, const double gy, const double gz,
        const double vx, const double vy, const double vz,
        double& ax, double& ay, double& az
    )
    {
        ax += sP*gx + c*vx;
        ay += sP*gy + c*vy;
        az += sP*gz + c*vz;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscousTerms
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
