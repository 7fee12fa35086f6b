/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::Cross

Description
    Cross (1965) fluid: shear thinning between a zero-shear and an
    infinite-shear plateau,
    \f[
        \mu(\dot\gamma) = \mu_\infty
          + \frac{\mu_0 - \mu_\infty}{1 + (\lambda\dot\gamma)^m}
    \f]
    with time constant \f$ \lambda \f$ [s] and rate exponent m [-]
    (OpenFOAM's CrossPowerLaw writes the same law with m for the time
    constant and n for the exponent).  mu_inf <= mu_0 is required, so the
    viscosity decreases from mu_0 at rest: bounded without
    regularisation, maxViscosity = mu_0 (less with gammaDotMin or muMax).
    gammaDotMin, muMin and muMax are optional, off by default.

    Reference:
    \verbatim
        Cross, M. M. (1965). Rheology of non-Newtonian fluids: a new flow
        equation for pseudoplastic systems. Journal of Colloid Science,
        20(5), 417-437.
    \endverbatim

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   Cross;

        CrossCoeffs
        {
            mu0     1;          // zero-shear viscosity [Pa s]
            muInf   0.001;      // infinite-shear viscosity [Pa s]
            lambda  0.5;        // time constant [s]
            m       0.7;        // rate exponent [-]
        }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        mu0         | zero-shear viscosity [Pa s], > 0     | yes      |
        muInf       | infinite-shear viscosity [Pa s] (1)  | yes      |
        lambda      | time constant [s], > 0               | yes      |
        m           | rate exponent [-], > 0               | yes      |
    \endtable
    (1) In [0, mu0].
    Regularisation entries (rheologyModel) off by default.

SourceFiles
    CrossFormula.H
    CrossRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_Cross_H
#define slurry_rheologyModels_Cross_H

#include "formulaRheology.H"
#include "CrossFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The Cross model: formulaRheology of CrossFormula
typedef formulaRheology<CrossFormula> Cross;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
