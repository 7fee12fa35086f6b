/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Casson viscosity with a Papanastasiou-type regularised yield term as an
    inline function of a POD struct (no OpenFOAM types):
    \f[
        \mu(\dot\gamma) = \left(\sqrt{\tau_y
            \frac{1 - e^{-m\dot\gamma}}{\dot\gamma}} + \sqrt{\mu_c}\right)^2,
        \qquad \mu(0) = \left(\sqrt{\tau_y m} + \sqrt{\mu_c}\right)^2
    \f]
    Finite everywhere; exact (no NaN) at gammaDot = 0.

See also
    Foam::slurry::rheologyModels::Casson
    Foam::slurry::papanastasiouFactor

SourceFiles
    CassonFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_CassonFormula_H
#define slurry_CassonFormula_H

#include "rheologyCoeffs.H"
#include "viscosityLimits.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Coefficients of the regularised Casson model
struct CassonCoeffs
{
    //- Yield stress [Pa]
    double tauY;

    //- Casson (high-shear) viscosity [Pa s]
    double muC;

    //- Papanastasiou regularisation exponent [s]
    double m;
};


//- The regularised Casson law for formulaRheology
struct CassonFormula
:
    decreasingRegularisation
{
    //- Dynamic viscosity [Pa s] at shear rate gammaDot [1/s]
    static double viscosity(const CassonCoeffs& c, const double gammaDot)
    {
        const double s =
            std::sqrt(c.tauY*papanastasiouFactor(c.m, gammaDot))
          + std::sqrt(c.muC);
        return s*s;
    }

    static constexpr formulaCoeffs<CassonCoeffs, 3> entries
    {{
        rheologyCoeff::yieldStress(&CassonCoeffs::tauY),
        {
            "muC", &CassonCoeffs::muC, coeffRange::positive,
            "Casson viscosity [Pa s]", "[Pa s]"
        },
        rheologyCoeff::papanastasiouExponent(&CassonCoeffs::m)
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
