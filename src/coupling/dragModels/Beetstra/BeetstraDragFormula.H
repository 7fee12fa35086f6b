/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Beetstra, van der Hoef & Kuipers (2007) drag for monodisperse spheres,
    from lattice-Boltzmann simulations of random arrays (0 <= phi <= 0.6,
    Re <= 1000), as inline functions (no OpenFOAM types).  With
    phi = 1 - eps and Re = eps rhoF d |u_r|/mu (superficial slip), the
    normalised drag
    \f[
        \hat F(\phi, Re) = \frac{10\phi}{(1-\phi)^2}
          + (1-\phi)^2 (1 + 1.5\sqrt{\phi})
          + \frac{0.413\, Re}{24 (1-\phi)^2}
            \frac{(1-\phi)^{-1} + 3\phi(1-\phi) + 8.4 Re^{-0.343}}
                 {1 + 10^{3\phi} Re^{-(1+4\phi)/2}}
    \f]
    is the drag on one particle over the Stokes drag on the superficial
    slip, 3 pi mu d U_s, U_s = eps u_r:
    \f[
        \mathbf{F} = 3\pi\mu d\, \varepsilon \hat F\, \mathbf{u}_r,
        \qquad \beta = 3\pi\mu d\, \varepsilon \hat F
    \f]
    This is the drag alone (the pressure-gradient force is separate):
    at Re -> 0 its first term is the Carman-Kozeny bed resistance times
    eps, consistent with a particle that also feels -V_p grad(p).
    At phi = 0 and Re -> 0, F^ = 1 (Stokes exactly).  The Re-dependent
    term is evaluated with numerator and denominator multiplied by
    Re^((1+4 phi)/2), so it is exactly 0 at Re = 0 (no 0 x infinity).

    Reference: in BeetstraDrag.H.

SourceFiles
    BeetstraDragFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_BeetstraDragFormula_H
#define slurry_BeetstraDragFormula_H

#include "dragLaw.H"
#include "formulaCoeff.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Beetstra's normalised drag F^(phi, Re) [-], phi in [0, 1), Re >= 0
inline double beetstraNormalisedDrag(const double phi, const double Re)
{
    const double eps = 1 - phi;
    const double eps2 = eps*eps;

    const double F0 = 10*phi/eps2 + eps2*(1 + 1.5*std::sqrt(phi));

    const double p = 0.5*(1 + 4*phi);
    const double Rep = std::pow(Re, p);
    const double F1 =
        0.413/(24*eps2)
       *(Rep*Re*(1/eps + 3*phi*eps) + 8.4*Rep*std::pow(Re, 0.657))
       /(Rep + std::pow(10.0, 3*phi));

    return F0 + F1;
}


//- The Beetstra drag coefficient beta [kg/s], F = beta u_r
struct BeetstraFormula
{
    double operator()
    (
        const double d, const double eps, const double rhoF,
        const double mu, const double magUr
    ) const
    {
        return
            3*dragLaw::pi*mu*d*eps
           *beetstraNormalisedDrag
            (
                1 - eps,
                dragLaw::superficialReynolds(d, eps, rhoF, mu, magUr)
            );
    }

    static constexpr formulaCoeffs<BeetstraFormula, 0> entries{};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
