/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "formulaRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Formula>
Foam::slurry::formulaRheology<Formula>::formulaRheology()
:
    rheologyModel(),
    coeffs_(),
    isDefault_()
{}


template<class Formula>
Foam::slurry::formulaRheology<Formula>::formulaRheology
(
    const dictionary& dict
)
:
    formulaRheology()
{
    const dictionary& c = coeffsDict(dict, typeName);
    const wordList keys(coeffKeys(Formula::entries));

    input::checkEntries
    (
        c,
        Formula::regularised ? withLimitEntries(keys) : keys
    );
    readCoeffs(c, Formula::entries, coeffs_, isDefault_);

    if constexpr (Formula::regularised)
    {
        setLimits(c);
    }
    else
    {
        maxViscosity_ = Formula::viscosity(coeffs_, 0);
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class Formula>
void Foam::slurry::formulaRheology<Formula>::setLimits
(
    const dictionary& coeffs
)
{
    readLimits(coeffs, Formula::singularAtRest(coeffs_));

    // Monotone in the shear rate: unbounded, or the supremum at the floor
    const bool unbounded = Formula::unboundedAbove(coeffs_);
    setMaxViscosity
    (
        coeffs,
        unbounded
      ? std::numeric_limits<double>::infinity()
      : Formula::viscosity(coeffs_, limits_.gammaDotMin),
        Formula::whyUnbounded[unbounded ? 0 : 1]
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Formula>
double Foam::slurry::formulaRheology<Formula>::viscosity
(
    const double gammaDot
) const
{
    const coeffsType& c = coeffs_;

    if constexpr (Formula::regularised)
    {
        return regularisedViscosity
        (
            limits_,
            [&c](double g) { return Formula::viscosity(c, g); },
            gammaDot
        );
    }
    else
    {
        return Formula::viscosity(c, gammaDot);
    }
}


template<class Formula>
void Foam::slurry::formulaRheology<Formula>::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const coeffsType c = coeffs_;

    if constexpr (Formula::regularised)
    {
        const viscosityLimits lim = limits_;
        sweepViscosity
        (
            [c, lim](double g)
            {
                return regularisedViscosity
                (
                    lim,
                    [&c](double x) { return Formula::viscosity(c, x); },
                    g
                );
            },
            gammaDot, mu, n
        );
    }
    else
    {
        // The shear rate is not read: the caller may skip computing it
        const double mu0 = Formula::viscosity(c, 0);

        #pragma omp parallel for schedule(static) if (n > 4096)
        for (std::size_t i = 0; i < n; ++i)
        {
            mu[i] = mu0;
        }
    }
}


template<class Formula>
void Foam::slurry::formulaRheology<Formula>::writeInfo(Ostream& os) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeffs(os, Formula::entries, coeffs_, isDefault_);

    if constexpr (Formula::regularised)
    {
        writeLimits(os);
    }
}


// ************************************************************************* //
