/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Cross viscosity as an inline function of a POD struct (no OpenFOAM
    types):
    \f[
        \mu(\dot\gamma) = \mu_\infty
          + \frac{\mu_0 - \mu_\infty}{1 + (\lambda\dot\gamma)^m}
    \f]
    Bounded between mu_0 (at rest) and mu_inf.

See also
    Foam::slurry::rheologyModels::Cross

SourceFiles
    CrossFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_CrossFormula_H
#define slurry_CrossFormula_H

#include "rheologyCoeffs.H"
#include "viscosityLimits.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Coefficients of the Cross model
struct CrossCoeffs
{
    //- Zero-shear viscosity [Pa s]
    double mu0;

    //- Infinite-shear viscosity [Pa s]
    double muInf;

    //- Time constant [s]
    double lambda;

    //- Rate exponent [-]
    double m;
};


//- The Cross law for formulaRheology
struct CrossFormula
:
    decreasingRegularisation
{
    //- Dynamic viscosity [Pa s] at shear rate gammaDot [1/s]
    static double viscosity(const CrossCoeffs& c, const double gammaDot)
    {
        return
            c.muInf
          + (c.mu0 - c.muInf)/(1 + std::pow(c.lambda*gammaDot, c.m));
    }

    static constexpr formulaCoeffs<CrossCoeffs, 4> entries
    {{
        rheologyCoeff::zeroShearViscosity(&CrossCoeffs::mu0),
        rheologyCoeff::infiniteShearViscosity(&CrossCoeffs::muInf),
        rheologyCoeff::timeConstant(&CrossCoeffs::lambda),
        {
            "m", &CrossCoeffs::m, coeffRange::positive,
            "rate exponent [-]", "[-]"
        }
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
