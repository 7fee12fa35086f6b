/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::powerLaw

Description
    Power-law (Ostwald-de Waele) fluid, the slurry model of Chen,
    Glowinski & Wheeler (2020, eq 16):
    \f[
        \mu(\dot\gamma) = K \dot\gamma^{\,n-1}
    \f]
    with K the flow consistency index [Pa s^n] and n the flow behaviour
    index [-] (n < 1 shear thinning, n > 1 shear thickening, n = 1
    Newtonian with mu = K).

    Regularisation (viscosityLimits.H): the formula is evaluated at
    max(gammaDot, gammaDotMin) and clamped to [muMin, muMax].  For n < 1
    the law is infinite at rest: if neither gammaDotMin nor muMax is
    given, gammaDotMin = 1e-3 1/s (printed by writeInfo as a default), so
    maxViscosity = K 1e-3^(n-1).  For n > 1 the viscosity grows without
    bound with the shear rate and muMax is required.

    Reference: Chen, Glowinski & Wheeler (2020), cited in full in
    concentrationTable.

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   powerLaw;

        powerLawCoeffs
        {
            K           1.49;   // flow consistency index [Pa s^n]
            n           0.132;  // flow behaviour index [-]
            gammaDotMin 0.1;    // optional shear-rate floor [1/s]
            muMax       50;     // optional viscosity cap [Pa s]
        }
    \endverbatim
    (K and n: the 30 % copper slurry as read from the extracted text of
    the paper's Table 1, whose column order is uncertain: see
    concentrationTable.)

    \table
        Property    | Description                        | Required | Default
        K           | consistency index [Pa s^n], > 0    | yes      |
        n           | flow behaviour index [-], > 0      | yes      |
    \endtable
    and the regularisation entries of rheologyModel: gammaDotMin defaults
    to 1e-3 if n < 1 and muMax is not given, else 0; muMax is required if
    n > 1.

SourceFiles
    powerLawFormula.H
    powerLawRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_powerLaw_H
#define slurry_rheologyModels_powerLaw_H

#include "formulaRheology.H"
#include "powerLawFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The powerLaw model: formulaRheology of powerLawFormula
typedef formulaRheology<powerLawFormula> powerLaw;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
