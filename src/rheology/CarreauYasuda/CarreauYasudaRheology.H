/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::CarreauYasuda

Description
    Carreau-Yasuda fluid: a zero-shear plateau, a power-law region of
    index n and an infinite-shear plateau,
    \f[
        \mu(\dot\gamma) = \mu_\infty + (\mu_0 - \mu_\infty)
          \left[1 + (\lambda\dot\gamma)^a\right]^{(n-1)/a}
    \f]
    with time constant \f$ \lambda \f$ [s] and transition exponent a
    (a = 2, the default, is the Carreau model; OpenFOAM's BirdCarreau
    is the same law with k for lambda).  mu_inf <= mu_0 is required.  For
    n <= 1 the viscosity decreases from mu_0 at rest, so it is bounded
    without regularisation (maxViscosity = mu_0, less with gammaDotMin or
    muMax); for n > 1 it grows without limit and muMax is required.
    gammaDotMin, muMin and muMax are optional, off by default.

    References:
    \verbatim
        Bird, R. B., Armstrong, R. C., & Hassager, O. (1987). Dynamics of
        polymeric liquids, Vol. 1: Fluid mechanics (2nd ed.). Wiley.

        Yasuda, K., Armstrong, R. C., & Cohen, R. E. (1981). Shear flow
        properties of concentrated solutions of linear and star branched
        polystyrenes. Rheologica Acta, 20(2), 163-178.
    \endverbatim

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   CarreauYasuda;

        CarreauYasudaCoeffs
        {
            mu0     1;          // zero-shear viscosity [Pa s]
            muInf   0.001;      // infinite-shear viscosity [Pa s]
            lambda  0.5;        // time constant [s]
            n       0.4;        // power-law index [-]
            a       2;          // optional transition exponent [-]
        }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        mu0         | zero-shear viscosity [Pa s], > 0     | yes      |
        muInf       | infinite-shear viscosity [Pa s] (1)  | yes      |
        lambda      | time constant [s], > 0               | yes      |
        n           | power-law index [-], > 0             | yes      |
        a           | transition exponent [-], > 0         | no       | 2
    \endtable
    (1) In [0, mu0].
    Regularisation entries (rheologyModel) off by default; muMax is
    required if n > 1 (and mu0 > muInf).

SourceFiles
    CarreauYasudaFormula.H
    CarreauYasudaRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_CarreauYasuda_H
#define slurry_rheologyModels_CarreauYasuda_H

#include "formulaRheology.H"
#include "CarreauYasudaFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The CarreauYasuda model: formulaRheology of CarreauYasudaFormula
typedef formulaRheology<CarreauYasudaFormula> CarreauYasuda;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
