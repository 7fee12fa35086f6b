/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::BinghamPapanastasiou

Description
    Bingham plastic, regularised after Papanastasiou (1987):
    \f[
        \mu(\dot\gamma) = \mu_p
          + \tau_y \frac{1 - e^{-m\dot\gamma}}{\dot\gamma}
    \f]
    with plastic viscosity \f$ \mu_p \f$, yield stress \f$ \tau_y \f$ and
    regularisation exponent m [s].  As m grows the stress approaches the
    ideal Bingham law \f$ \tau = \tau_y + \mu_p\dot\gamma \f$ above the
    yield stress; at rest the viscosity is finite,
    \f$ \mu(0) = \mu_p + \tau_y m \f$ (evaluated exactly, no NaN), which is
    maxViscosity (less if muMax is given).  The regularisation is
    therefore built in; gammaDotMin, muMin and muMax are optional extras
    (viscosityLimits.H), all off by default.

    Reference: Papanastasiou (1987), cited in full in viscosityLimits.H.

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   BinghamPapanastasiou;

        BinghamPapanastasiouCoeffs
        {
            muP     0.01;       // plastic viscosity [Pa s]
            tauY    2;          // yield stress [Pa]
            m       100;        // regularisation exponent [s]
        }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        muP         | plastic viscosity [Pa s], > 0      | yes      |
        tauY        | yield stress [Pa], >= 0            | yes      |
        m           | regularisation exponent [s], > 0   | yes      |
    \endtable
    Regularisation entries (rheologyModel) off by default.

SourceFiles
    BinghamPapanastasiouFormula.H
    BinghamPapanastasiouRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_BinghamPapanastasiou_H
#define slurry_rheologyModels_BinghamPapanastasiou_H

#include "formulaRheology.H"
#include "BinghamPapanastasiouFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The Bingham-Papanastasiou model: formulaRheology of its formula
typedef formulaRheology<BinghamPapanastasiouFormula>
    BinghamPapanastasiou;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
