/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Pressure of the n fluid particles from the densities being evaluated
    by the equation of state.  With a coupling (eps, the fluid fraction,
    not null) the density is the superficial one, eps rho, and the
    equation of state takes the liquid's own, rho.

\*---------------------------------------------------------------------------*/

#ifndef slurry_liquidPressure_H
#define slurry_liquidPressure_H

#include "taitEquation.H"
#include "particleField.H"

namespace Foam
{
namespace slurry
{

inline void liquidPressure
(
    const taitEquation& eos,
    const double* rho,
    const double* eps,
    const std::size_t n,
    double* P
)
{
    #pragma omp parallel for schedule(static) if(n >= neighbourThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        P[i] = eos.pressure(eps ? rho[i]/eps[i] : rho[i]);
    }
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
