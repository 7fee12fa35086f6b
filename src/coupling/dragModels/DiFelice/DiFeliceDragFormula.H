/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Di Felice (1994) drag with the Dallavalle (1948) single-sphere drag
    coefficient, as inline functions (no OpenFOAM types):
    \f[
        C_d(Re) = \left(0.63 + \frac{4.8}{\sqrt{Re}}\right)^2, \qquad
        \chi(Re) = 3.7 - 0.65
                   \exp\left(-\frac{(1.5 - \log_{10} Re)^2}{2}\right)
    \f]
    \f[
        \mathbf{F} = \tfrac12 C_d(Re) \rho_f \frac{\pi d^2}{4}
                     \varepsilon^2 |\mathbf{u}_r| \mathbf{u}_r
                     \varepsilon^{-\chi(Re)}
                   = \beta \mathbf{u}_r, \qquad
        \beta = \tfrac12 \rho_f \frac{\pi d^2}{4}
                \varepsilon^{2-\chi}\, C_d |\mathbf{u}_r|,
        \qquad Re = \frac{\varepsilon \rho_f d |\mathbf{u}_r|}{\mu}
    \f]
    with u_r the interstitial slip (dragLaw.H): eps^2 |u_r| u_r =
    |U_s| U_s with U_s = eps u_r the superficial slip, so Cd, Re and the
    eps^-chi correction all act on the superficial slip, as in Di Felice's
    paper.  beta is evaluated as
        C_d |u_r| = (0.63 sqrt|u_r| + 4.8 sqrt(mu/(eps rhoF d)))^2,
    which is exact and finite at u_r = 0 (beta -> the low-Re limit
    23.04/24 of the Stokes coefficient 3 pi mu d at eps = 1).
    chi(Re <= 0) = 3.7 (its limit).

    References: in DiFeliceDrag.H.

SourceFiles
    DiFeliceDragFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_DiFeliceDragFormula_H
#define slurry_DiFeliceDragFormula_H

#include "dragLaw.H"
#include "formulaCoeff.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Dallavalle drag coefficient of a single sphere [-] at Re > 0
inline double dallavalleCd(const double Re)
{
    const double a = 0.63 + 4.8/std::sqrt(Re);
    return a*a;
}


//- Di Felice's exponent chi [-] at Re >= 0 (3.7 at Re = 0)
inline double diFeliceChi(const double Re)
{
    if (!(Re > 0))
    {
        return 3.7;
    }
    const double t = 1.5 - std::log10(Re);
    return 3.7 - 0.65*std::exp(-0.5*t*t);
}


//- The Di Felice drag coefficient beta [kg/s], F = beta u_r
struct DiFeliceFormula
{
    double operator()
    (
        const double d, const double eps, const double rhoF,
        const double mu, const double magUr
    ) const
    {
        const double Re = dragLaw::superficialReynolds(d, eps, rhoF, mu, magUr);

        // sqrt(Cd |u_r|), finite at u_r = 0
        const double s =
            0.63*std::sqrt(magUr) + 4.8*std::sqrt(mu/(eps*rhoF*d));

        return
            0.5*rhoF*dragLaw::projectedArea(d)*s*s
           *std::pow(eps, 2 - diFeliceChi(Re));
    }

    static constexpr formulaCoeffs<DiFeliceFormula, 0> entries{};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
