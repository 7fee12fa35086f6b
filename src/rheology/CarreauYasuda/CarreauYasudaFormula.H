/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Carreau-Yasuda viscosity as an inline function of a POD struct (no
    OpenFOAM types):
    \f[
        \mu(\dot\gamma) = \mu_\infty + (\mu_0 - \mu_\infty)
          \left[1 + (\lambda\dot\gamma)^a\right]^{(n-1)/a}
    \f]
    a = 2 is the Carreau model.

See also
    Foam::slurry::rheologyModels::CarreauYasuda

SourceFiles
    CarreauYasudaFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_CarreauYasudaFormula_H
#define slurry_CarreauYasudaFormula_H

#include "rheologyCoeffs.H"
#include "viscosityLimits.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Coefficients of the Carreau-Yasuda model
struct CarreauYasudaCoeffs
{
    //- Zero-shear viscosity [Pa s]
    double mu0;

    //- Infinite-shear viscosity [Pa s]
    double muInf;

    //- Time constant [s]
    double lambda;

    //- Power-law index [-]
    double n;

    //- Yasuda transition exponent [-]
    double a;
};


//- The Carreau-Yasuda law for formulaRheology
struct CarreauYasudaFormula
:
    decreasingRegularisation
{
    //- Dynamic viscosity [Pa s] at shear rate gammaDot [1/s]
    static double viscosity(const CarreauYasudaCoeffs& c, const double gammaDot)
    {
        return
            c.muInf
          + (c.mu0 - c.muInf)
           *std::pow(1 + std::pow(c.lambda*gammaDot, c.a), (c.n - 1)/c.a);
    }

    static constexpr formulaCoeffs<CarreauYasudaCoeffs, 5> entries
    {{
        rheologyCoeff::zeroShearViscosity(&CarreauYasudaCoeffs::mu0),
        rheologyCoeff::infiniteShearViscosity(&CarreauYasudaCoeffs::muInf),
        rheologyCoeff::timeConstant(&CarreauYasudaCoeffs::lambda),
        {
            "n", &CarreauYasudaCoeffs::n, coeffRange::positive,
            "power-law index [-]", "[-]"
        },
        {
            "a", &CarreauYasudaCoeffs::a, coeffRange::positive,
            "transition exponent [-]", "[-]", nullptr, 2
        }
    }};

    //- Grows without limit for n > 1, unless mu0 = muInf (a constant)
    static bool unboundedAbove(const CarreauYasudaCoeffs& c)
    {
        return c.n > 1 && c.mu0 != c.muInf;
    }

    static constexpr const char* whyUnbounded[2] =
    {
        powerLawRegularisation::whyUnbounded[0],
        powerLawRegularisation::whyUnbounded[0]
    };
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
