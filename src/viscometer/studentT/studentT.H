/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    Student's t distribution with nu degrees of freedom (nu > 0, real),
    for confidence intervals of least-squares coefficients.

    The distribution function comes from the regularised incomplete beta
    function (evaluated by its continued fraction, modified Lentz
    algorithm, with the symmetry \f$ I_x(a,b) = 1 - I_{1-x}(b,a) \f$ where
    that converges faster):
    \f[
        P(T > t) = \frac{1}{2} I_{\nu/(\nu + t^2)}
            \left(\frac{\nu}{2}, \frac{1}{2}\right), \quad t \ge 0
    \f]
    and the quantile by bisection on the upper tail (monotone), to about
    1e-14 relative.  Known values: t(0.975; 1) = 12.7062,
    t(0.975; 6) = 2.4469, t(0.975; 30) = 2.0423.

    Reference:
    \verbatim
        Abramowitz, M., & Stegun, I. A. (1964). Handbook of mathematical
        functions, 26.5.8 and 26.7.1. National Bureau of Standards.
    \endverbatim

SourceFiles
    studentT.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_studentT_H
#define slurry_viscometer_studentT_H

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- Regularised incomplete beta function I_x(a, b); a, b > 0, 0 <= x <= 1
double regularisedIncompleteBeta
(
    const double a,
    const double b,
    const double x
);

//- Distribution function P(T <= t) of Student's t with nu > 0 dof
double studentTCdf(const double t, const double nu);

//- Quantile: the t with P(T <= t) = p, 0 < p < 1, nu > 0 dof
double studentTQuantile(const double p, const double nu);

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
