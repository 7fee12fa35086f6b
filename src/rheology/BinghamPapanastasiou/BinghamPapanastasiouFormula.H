/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Bingham plastic with Papanastasiou's regularisation as an inline
    function of a POD struct (no OpenFOAM types):
    \f[
        \mu(\dot\gamma) = \mu_p
          + \tau_y \frac{1 - e^{-m\dot\gamma}}{\dot\gamma},
        \qquad \mu(0) = \mu_p + \tau_y m
    \f]
    Finite everywhere; exact (no NaN) at gammaDot = 0.

See also
    Foam::slurry::rheologyModels::BinghamPapanastasiou
    Foam::slurry::papanastasiouFactor

SourceFiles
    BinghamPapanastasiouFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_BinghamPapanastasiouFormula_H
#define slurry_BinghamPapanastasiouFormula_H

#include "rheologyCoeffs.H"
#include "viscosityLimits.H"

namespace Foam
{
namespace slurry
{

//- Coefficients of the Bingham-Papanastasiou model
struct BinghamPapanastasiouCoeffs
{
    //- Plastic viscosity [Pa s]
    double muP;

    //- Yield stress [Pa]
    double tauY;

    //- Papanastasiou regularisation exponent [s]
    double m;
};


//- The Bingham-Papanastasiou law for formulaRheology
struct BinghamPapanastasiouFormula
:
    decreasingRegularisation
{
    //- Dynamic viscosity [Pa s] at shear rate gammaDot [1/s]
    static double viscosity
    (
        const BinghamPapanastasiouCoeffs& c,
        const double gammaDot
    )
    {
        return c.muP + c.tauY*papanastasiouFactor(c.m, gammaDot);
    }

    static constexpr formulaCoeffs<BinghamPapanastasiouCoeffs, 3> entries
    {{
        {
            "muP", &BinghamPapanastasiouCoeffs::muP, coeffRange::positive,
            "plastic viscosity [Pa s]", "[Pa s]"
        },
        rheologyCoeff::yieldStress(&BinghamPapanastasiouCoeffs::tauY),
        rheologyCoeff::papanastasiouExponent(&BinghamPapanastasiouCoeffs::m)
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
