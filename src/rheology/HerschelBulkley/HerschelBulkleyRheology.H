/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::HerschelBulkley

Description
    Herschel-Bulkley fluid, a yield stress followed by a power law,
    \f$ \tau = \tau_y + K\dot\gamma^n \f$ above yield, with the yield term
    regularised after Papanastasiou (1987):
    \f[
        \mu(\dot\gamma) = \tau_y \frac{1 - e^{-m\dot\gamma}}{\dot\gamma}
          + K \dot\gamma^{\,n-1}
    \f]
    Regularisation, both parts documented here:
      - the yield term uses the exponent m [s] (required) and tends to
        \f$ \tau_y m \f$ at rest, as in BinghamPapanastasiou;
      - the power-law term is infinite at rest for n < 1, so the shear-rate
        floor and viscosity clamp of viscosityLimits.H apply to the whole
        formula: if neither gammaDotMin nor muMax is given and n < 1,
        gammaDotMin = 1e-3 1/s (printed as a default).  For n > 1 muMax is
        required.
    This differs from OpenFOAM's v1912 HerschelBulkley (min(nu0, ...), a
    viscosity cap only, no Papanastasiou term); muMax gives that cap here.

    References:
    \verbatim
        Herschel, W. H., & Bulkley, R. (1926). Konsistenzmessungen von
        Gummi-Benzolloesungen. Kolloid-Zeitschrift, 39(4), 291-300.
    \endverbatim
    and Papanastasiou (1987), cited in full in viscosityLimits.H.

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   HerschelBulkley;

        HerschelBulkleyCoeffs
        {
            tauY    2;          // yield stress [Pa]
            K       0.5;        // flow consistency index [Pa s^n]
            n       0.6;        // flow behaviour index [-]
            m       100;        // regularisation exponent [s]
            muMax   200;        // optional viscosity cap [Pa s]
        }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        tauY        | yield stress [Pa], >= 0            | yes      |
        K           | consistency index [Pa s^n], > 0    | yes      |
        n           | flow behaviour index [-], > 0      | yes      |
        m           | regularisation exponent [s], > 0   | yes      |
    \endtable
    and gammaDotMin, muMin, muMax (rheologyModel) with their defaults as
    for powerLaw.

SourceFiles
    HerschelBulkleyFormula.H
    HerschelBulkleyRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_HerschelBulkley_H
#define slurry_rheologyModels_HerschelBulkley_H

#include "formulaRheology.H"
#include "HerschelBulkleyFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The HerschelBulkley model: formulaRheology of HerschelBulkleyFormula
typedef formulaRheology<HerschelBulkleyFormula> HerschelBulkley;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
