/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscosityLimits

Description
    Regularisation shared by the generalised-Newtonian models, as plain
    inline functions of a POD struct (no OpenFOAM types: usable and testable
    on its own).

    Two mechanisms, applied in this order:
      -# a shear-rate floor (SPHinXsys style): the formula is evaluated at
         \f$ \max(\dot\gamma, \dot\gamma_{min}) \f$, so below gammaDotMin
         the fluid is Newtonian with the viscosity it has at gammaDotMin;
      -# a viscosity clamp (OpenFOAM nuMin/nuMax style): the result is
         bounded to \f$ [\mu_{min}, \mu_{max}] \f$.
    \f[
        \mu = \min\big(\max\big(f(\max(\dot\gamma, \dot\gamma_{min})),
              \mu_{min}\big), \mu_{max}\big)
    \f]
    A NaN shear rate gives a NaN viscosity (the solver's NaN check sees
    it); it is never hidden by the limits.

    Also here: the Papanastasiou (1987) factor
    \f$ (1 - e^{-m\dot\gamma})/\dot\gamma \f$, which replaces
    \f$ 1/\dot\gamma \f$ in a yield-stress term and tends to m (finite)
    as \f$ \dot\gamma \to 0 \f$; it is evaluated without cancellation near
    0 and is exactly m at 0.

    Also here: the two shapes of law that formulaRheology regularises
    (powerLawRegularisation, decreasingRegularisation): whether the law is
    infinite at rest, whether it grows without limit, and why.

    Reference:
    \verbatim
        Papanastasiou, T. C. (1987). Flows of materials with yield.
        Journal of Rheology, 31(5), 385-404.
    \endverbatim

SourceFiles
    viscosityLimits.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscosityLimits_H
#define slurry_viscosityLimits_H

#include <cmath>
#include <limits>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Struct viscosityLimits Declaration
\*---------------------------------------------------------------------------*/

struct viscosityLimits
{
    //- Shear-rate floor [1/s] (0: none)
    double gammaDotMin = 0;

    //- Lower viscosity clamp [Pa s] (0: none)
    double muMin = 0;

    //- Upper viscosity clamp [Pa s] (infinity: none)
    double muMax = std::numeric_limits<double>::infinity();
};


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- The shear rate at which the formula is evaluated (NaN passes through)
inline double limitedShearRate(const viscosityLimits& lim, double gammaDot)
{
    return gammaDot < lim.gammaDotMin ? lim.gammaDotMin : gammaDot;
}


//- The viscosity clamped to [muMin, muMax] (NaN passes through)
inline double limitedViscosity(const viscosityLimits& lim, double mu)
{
    if (mu < lim.muMin)
    {
        return lim.muMin;
    }
    if (mu > lim.muMax)
    {
        return lim.muMax;
    }
    return mu;
}


//- The formula f (a callable double -> double) under both limits
template<class Formula>
inline double regularisedViscosity
(
    const viscosityLimits& lim,
    const Formula& f,
    double gammaDot
)
{
    return limitedViscosity(lim, f(limitedShearRate(lim, gammaDot)));
}


//- Papanastasiou factor (1 - exp(-m gammaDot))/gammaDot [s], m [s]:
//  m exactly at gammaDot = 0, no cancellation for small m gammaDot
inline double papanastasiouFactor(double m, double gammaDot)
{
    const double x = m*gammaDot;
    if (x < 1e-8)
    {
        // (1 - e^-x)/x = 1 - x/2 + x^2/6 - ...: truncation < 2e-17
        return m*(1 - 0.5*x);
    }
    return -std::expm1(-x)/gammaDot;
}


/*---------------------------------------------------------------------------*\
                 Struct powerLawRegularisation Declaration
\*---------------------------------------------------------------------------*/

//- How formulaRheology regularises a law with a power-law term
//  K gammaDot^(n-1): infinite at rest for n < 1, growing without limit
//  for n > 1 (decreasing otherwise)
struct powerLawRegularisation
{
    static constexpr bool regularised = true;

    template<class Coeffs>
    static bool singularAtRest(const Coeffs& c)
    {
        return c.n < 1;
    }

    template<class Coeffs>
    static bool unboundedAbove(const Coeffs& c)
    {
        return c.n > 1;
    }

    static constexpr const char* whyUnbounded[2] =
    {
        "n > 1, the viscosity grows without limit with the shear rate",
        "n < 1 and gammaDotMin = 0, the viscosity is infinite at rest"
    };
};


/*---------------------------------------------------------------------------*\
                 Struct decreasingRegularisation Declaration
\*---------------------------------------------------------------------------*/

//- How formulaRheology regularises a law that is finite at rest and
//  decreases with the shear rate (its supremum is at the floor)
struct decreasingRegularisation
{
    static constexpr bool regularised = true;

    template<class Coeffs>
    static bool singularAtRest(const Coeffs&)
    {
        return false;
    }

    template<class Coeffs>
    static bool unboundedAbove(const Coeffs&)
    {
        return false;
    }

    static constexpr const char* whyUnbounded[2] = {"never", "never"};
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
