/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The viscosity of a liquid that carries the solids' suspension stress
    (suspensionViscosity): at every fluid particle a,
    \f[
        \mu_a = r_a\, \mu_{carrier}(X_a \dot\gamma_a)
    \f]
    with the relative viscosity r_a and the shear-rate factor X_a that the
    coupling sets from the local solids fraction, and the carrier's
    viscosity at the bulk shear rate, mu_carrier(gammaDot_a), kept apart
    (the drag on the solids and the carrier's share of the wall loads);
    'suspensionShare' is 1 - mu_carrier/mu_a, the share of the viscous
    stress that the suspension adds.

SourceFiles
    mixtureViscosity.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_mixtureViscosity_H
#define slurry_mixtureViscosity_H

#include "rheologyModel.H"

#include <vector>

namespace Foam
{
namespace slurry
{

//- The per-particle fields of the mixture's viscosity
struct mixtureFields
{
    const double* relativeViscosity;
    const double* shearRateFactor;
    double* carrierViscosity;
    double* suspensionShare;
};


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- mu of n particles from the carrier at gammaDot (null: a Newtonian
//  carrier, whose viscosity is the same at every rate); scratch is
//  resized as needed
inline void mixtureViscosity
(
    const rheologyModel& carrier,
    const double* gammaDot,
    const mixtureFields& f,
    const std::size_t n,
    double* mu,
    std::vector<double>& scratch
)
{
    const double* r = f.relativeViscosity;
    if (!gammaDot)
    {
        const double mu0 = carrier.viscosity(0);
        for (std::size_t a = 0; a < n; ++a)
        {
            f.carrierViscosity[a] = mu0;
            mu[a] = r[a]*mu0;
        }
    }
    else
    {
        scratch.resize(n);
        for (std::size_t a = 0; a < n; ++a)
        {
            scratch[a] = f.shearRateFactor[a]*gammaDot[a];
        }
        carrier.correct(scratch.data(), mu, n);
        carrier.correct(gammaDot, f.carrierViscosity, n);
        for (std::size_t a = 0; a < n; ++a)
        {
            mu[a] *= r[a];
        }
    }
    for (std::size_t a = 0; a < n; ++a)
    {
        f.suspensionShare[a] =
            mu[a] > 0 ? 1 - f.carrierViscosity[a]/mu[a] : 0;
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
