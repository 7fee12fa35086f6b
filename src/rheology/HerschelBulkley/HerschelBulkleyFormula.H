/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Herschel-Bulkley viscosity with a Papanastasiou-regularised yield term
    as an inline function of a POD struct (no OpenFOAM types):
    \f[
        \mu(\dot\gamma) = \tau_y \frac{1 - e^{-m\dot\gamma}}{\dot\gamma}
          + K \dot\gamma^{\,n-1}
    \f]
    The yield term is finite at rest (-> tau_y m); the power-law term is
    infinite at rest for n < 1: the caller applies viscosityLimits.

See also
    Foam::slurry::rheologyModels::HerschelBulkley
    Foam::slurry::papanastasiouFactor

SourceFiles
    HerschelBulkleyFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_HerschelBulkleyFormula_H
#define slurry_HerschelBulkleyFormula_H

#include "rheologyCoeffs.H"
#include "viscosityLimits.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Coefficients of the Herschel-Bulkley-Papanastasiou model
struct HerschelBulkleyCoeffs
{
    //- Yield stress [Pa]
    double tauY;

    //- Flow consistency index [Pa s^n]
    double K;

    //- Flow behaviour index [-]
    double n;

    //- Papanastasiou regularisation exponent [s]
    double m;
};


//- The Herschel-Bulkley-Papanastasiou law for formulaRheology
struct HerschelBulkleyFormula
:
    powerLawRegularisation
{
    //- Dynamic viscosity [Pa s] at shear rate gammaDot [1/s], unlimited
    static double viscosity
    (
        const HerschelBulkleyCoeffs& c,
        const double gammaDot
    )
    {
        return
            c.tauY*papanastasiouFactor(c.m, gammaDot)
          + c.K*std::pow(gammaDot, c.n - 1);
    }

    static constexpr formulaCoeffs<HerschelBulkleyCoeffs, 4> entries
    {{
        rheologyCoeff::yieldStress(&HerschelBulkleyCoeffs::tauY),
        rheologyCoeff::consistencyIndex(&HerschelBulkleyCoeffs::K),
        rheologyCoeff::behaviourIndex(&HerschelBulkleyCoeffs::n),
        rheologyCoeff::papanastasiouExponent(&HerschelBulkleyCoeffs::m)
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
