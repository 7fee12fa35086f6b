/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Power-law (Ostwald-de Waele) viscosity as an inline function of a POD
    struct (no OpenFOAM types), unregularised:
    \f[
        \mu(\dot\gamma) = K \dot\gamma^{\,n-1}
    \f]
    (Chen, Glowinski & Wheeler 2020, eq 16).  Infinite at rest for n < 1:
    the caller applies viscosityLimits.

See also
    Foam::slurry::rheologyModels::powerLaw
    Foam::slurry::viscosityLimits

SourceFiles
    powerLawFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_powerLawFormula_H
#define slurry_powerLawFormula_H

#include "rheologyCoeffs.H"
#include "viscosityLimits.H"

#include <cmath>

namespace Foam
{
namespace slurry
{

//- Coefficients of the power law
struct powerLawCoeffs
{
    //- Flow consistency index [Pa s^n]
    double K;

    //- Flow behaviour index [-]
    double n;
};


//- The power law for formulaRheology
struct powerLawFormula
:
    powerLawRegularisation
{
    //- Dynamic viscosity [Pa s] at shear rate gammaDot [1/s], unregularised
    static double viscosity(const powerLawCoeffs& c, const double gammaDot)
    {
        return c.K*std::pow(gammaDot, c.n - 1);
    }

    static constexpr formulaCoeffs<powerLawCoeffs, 2> entries
    {{
        rheologyCoeff::consistencyIndex(&powerLawCoeffs::K),
        rheologyCoeff::behaviourIndex(&powerLawCoeffs::n)
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
