/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::Casson

Description
    Casson (1959) fluid, \f$ \sqrt{\tau} = \sqrt{\tau_y}
    + \sqrt{\mu_c\dot\gamma} \f$ above yield, i.e.
    \f$ \mu = (\sqrt{\tau_y/\dot\gamma} + \sqrt{\mu_c})^2 \f$, with the
    Papanastasiou's (1987) exponential factor applied to the yield term
    (see Mitsoulis, 2007, for regularised viscoplastic models):
    \f[
        \mu(\dot\gamma) = \left(\sqrt{\tau_y
            \frac{1 - e^{-m\dot\gamma}}{\dot\gamma}} + \sqrt{\mu_c}\right)^2
    \f]
    with Casson viscosity \f$ \mu_c \f$ and exponent m [s].  At rest the
    viscosity is finite, \f$ (\sqrt{\tau_y m} + \sqrt{\mu_c})^2 \f$, which
    is maxViscosity (less with muMax); gammaDotMin, muMin and muMax are
    optional, off by default.  (OpenFOAM's v1912 Casson clamps nu to
    [nuMin, nuMax] instead; muMax does that here.)

    References:
    \verbatim
        Casson, N. (1959). A flow equation for pigment-oil suspensions of
        the printing ink type. In C. C. Mill (Ed.), Rheology of Disperse
        Systems (pp. 84-104). Pergamon.

        Mitsoulis, E. (2007). Flows of viscoplastic materials: models and
        computations. Rheology Reviews, 2007, 135-178.
    \endverbatim

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   Casson;

        CassonCoeffs
        {
            tauY    2;          // yield stress [Pa]
            muC     0.005;      // Casson viscosity [Pa s]
            m       100;        // regularisation exponent [s]
        }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        tauY        | yield stress [Pa], >= 0            | yes      |
        muC         | Casson viscosity [Pa s], > 0       | yes      |
        m           | regularisation exponent [s], > 0   | yes      |
    \endtable
    Regularisation entries (rheologyModel) off by default.

SourceFiles
    CassonFormula.H
    CassonRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_Casson_H
#define slurry_rheologyModels_Casson_H

#include "formulaRheology.H"
#include "CassonFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The Casson model: formulaRheology of CassonFormula
typedef formulaRheology<CassonFormula> Casson;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
