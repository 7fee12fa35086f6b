/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Gidaspow (1994) drag: Ergun (1952) in dense regions, Wen & Yu (1966)
    in dilute ones, as inline functions of a POD struct (no OpenFOAM
    types).  With phi = 1 - eps, V = pi d^3/6, A = pi d^2/4, u_r the
    interstitial slip and F = beta u_r the force on one particle:

    eps < epsSwitch (Ergun), from the two-fluid exchange coefficient
    K = 150 phi^2 mu/(eps d^2) + 1.75 phi rhoF |u_r|/d and beta = K V/phi:
    \f[
        \beta = V \left( \frac{150 \phi \mu}{\varepsilon d^2}
              + \frac{1.75 \rho_f |\mathbf{u}_r|}{d} \right)
    \f]
    eps >= epsSwitch (Wen-Yu), K = 3/4 Cd eps phi rhoF |u_r|/d eps^-2.65:
    \f[
        \beta = \tfrac12 \rho_f A\, \varepsilon^{2-3.65}\, C_d |\mathbf{u}_r|,
        \qquad
        C_d = \frac{24}{Re}\left(1 + 0.15 Re^{0.687}\right) \;(Re < 1000),
        \quad 0.44 \;(Re \ge 1000)
    \f]
    with Re = eps rhoF d |u_r|/mu: the same structure as Di Felice with a
    constant exponent chi = 3.65 and the Schiller-Naumann Cd.
    C_d |u_r| = 24 mu/(eps rhoF d) (1 + 0.15 Re^0.687) is finite at u_r = 0
    (beta = 3 pi mu d eps^-2.65 there).

    The switch is discontinuous (at eps = 0.8 and Re -> 0 the Ergun beta is
    15 % above the Wen-Yu one); the Ergun branch is meant for packed and
    dense regions only.  epsSwitch = 0.8 is Gidaspow's value.

    References: in ErgunWenYuDrag.H.

SourceFiles
    ErgunWenYuDragFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_ErgunWenYuDragFormula_H
#define slurry_ErgunWenYuDragFormula_H

#include "dragLaw.H"
#include "formulaCoeff.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Wen-Yu (Schiller-Naumann) Cd times |u_r| [m/s], finite at u_r = 0
inline double wenYuCdMagUr
(
    const double d,
    const double eps,
    const double rhoF,
    const double mu,
    const double magUr
)
{
    const double Re = dragLaw::superficialReynolds(d, eps, rhoF, mu, magUr);
    if (Re < 1000)
    {
        return 24*mu/(eps*rhoF*d)*(1 + 0.15*std::pow(Re, 0.687));
    }
    return 0.44*magUr;
}


//- The Gidaspow (Ergun / Wen-Yu) drag coefficient beta [kg/s]
struct ErgunWenYuFormula
{
    //- Fluid fraction below which the Ergun branch is used [-]
    double epsSwitch = 0.8;

    double operator()
    (
        const double d, const double eps, const double rhoF,
        const double mu, const double magUr
    ) const
    {
        if (eps < epsSwitch)
        {
            const double phi = 1 - eps;
            return
                dragLaw::sphereVolume(d)
               *(150*phi*mu/(eps*d*d) + 1.75*rhoF*magUr/d);
        }
        return
            0.5*rhoF*dragLaw::projectedArea(d)*std::pow(eps, -1.65)
           *wenYuCdMagUr(d, eps, rhoF, mu, magUr);
    }

    static constexpr formulaCoeffs<ErgunWenYuFormula, 1> entries
    {{
        {
            "epsSwitch", &ErgunWenYuFormula::epsSwitch, coeffRange::fraction,
            "fluid fraction of the Ergun/Wen-Yu switch", "[-]", nullptr, 0.8
        }
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
