/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Power-law coefficients K(c), n(c) interpolated in a table of measured
    points against the solids mass concentration c, as inline functions of
    POD structs (no OpenFOAM types).  Between neighbouring points c_i and
    c_{i+1}, with t = (c - c_i)/(c_{i+1} - c_i):
    \f[
        n = n_i + t (n_{i+1} - n_i)
    \f]
    and K either linearly (the default, following the "pseudo-linear"
    correlations of Chen, Glowinski & Wheeler 2020, Fig. 7)
    \f[
        K = K_i + t (K_{i+1} - K_i)
    \f]
    or log-linearly (geometric; K stays positive and follows an
    exponential growth of K with c exactly)
    \f[
        K = K_i^{1-t} K_{i+1}^{\,t}
    \f]
    The viscosity is then powerLawFormula::viscosity with these
    coefficients.

See also
    Foam::slurry::rheologyModels::concentrationTable
    powerLawFormula.H

SourceFiles
    concentrationTableFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_concentrationTableFormula_H
#define slurry_concentrationTableFormula_H

#include "powerLawFormula.H"

#include <cmath>
#include <cstddef>

namespace Foam
{
namespace slurry
{

//- One measured point of the table
struct concentrationPoint
{
    //- Solids mass concentration [-]
    double c;

    //- Flow consistency index [Pa s^n]
    double K;

    //- Flow behaviour index [-]
    double n;
};


//- K and n at concentration c.  Requires size >= 1, the points sorted by
//  strictly increasing c, K > 0, and c within [points[0].c,
//  points[size-1].c] (no extrapolation: the caller checks).  logK: K
//  interpolated log-linearly, otherwise linearly; n always linearly.
inline powerLawCoeffs interpolatePowerLawCoeffs
(
    const concentrationPoint* points,
    const std::size_t size,
    const double c,
    const bool logK
)
{
    if (size == 1 || c <= points[0].c)
    {
        return powerLawCoeffs{points[0].K, points[0].n};
    }
    if (c >= points[size - 1].c)
    {
        return powerLawCoeffs{points[size - 1].K, points[size - 1].n};
    }

    std::size_t i = 0;
    while (i + 2 < size && points[i + 1].c <= c)
    {
        ++i;
    }
    const concentrationPoint& a = points[i];
    const concentrationPoint& b = points[i + 1];
    const double t = (c - a.c)/(b.c - a.c);

    const double K =
        logK
      ? a.K*std::pow(b.K/a.K, t)
      : a.K + t*(b.K - a.K);

    return powerLawCoeffs{K, a.n + t*(b.n - a.n)};
}


//- The concentration table for formulaRheology: the power law at the
//  interpolated K(c), n(c), which the model reads itself
struct concentrationTableFormula
:
    powerLawFormula
{
    static constexpr const char* whyUnbounded[2] =
    {
        "n(c) > 1, the viscosity grows without limit with the shear rate",
        "n(c) < 1 and gammaDotMin = 0, the viscosity is infinite at rest"
    };
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
