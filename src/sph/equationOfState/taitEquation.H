/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Tait equation of state of the weakly compressible liquid (paper eq 17):
    \f[
        P = B \left[ \left(\frac{\rho}{\rho_0}\right)^\gamma - 1 \right]
          + P_b,
        \qquad B = \frac{c_s^2 \rho_0}{\gamma}, \quad \gamma = 7
    \f]
    with the speed of sound c_s given, or from the paper's rule (eq 18)
    c_s = 10 V for a reference (largest expected) velocity V, which keeps
    density variations near 1 %.  P_b is an optional background pressure.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_taitEquation_H
#define slurry_taitEquation_H

#include <cmath>

namespace Foam
{
namespace slurry
{

struct taitEquation
{
    double rho0;
    double c0;
    double gamma;
    double pBackground;

    double B() const { return c0*c0*rho0/gamma; }

    double pressure(double rho) const
    {
        const double x = rho/rho0;
        const double x2 = x*x;
        const double x7 = gamma == 7 ? x2*x2*x2*x : std::pow(x, gamma);
        return B()*(x7 - 1) + pBackground;
    }

    //- Inverse: density of a pressure
    double density(double p) const
    {
        const double arg = (p - pBackground)/B() + 1;
        return rho0*std::pow(arg > 1e-6 ? arg : 1e-6, 1/gamma);
    }

    //- Local speed of sound sqrt(dP/drho)
    double soundSpeed(double rho) const
    {
        return c0*std::pow(rho/rho0, 0.5*(gamma - 1));
    }
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
