/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "powerLawRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{
    defineTypeNameAndDebug(powerLaw, 0);
    addToRunTimeSelectionTable(rheologyModel, powerLaw, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::powerLaw::powerLaw(const dictionary& dict)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries(c, withLimitEntries({"K", "n"}));

    coeffs_.K = input::readPositive
    (
        c, "K", "flow consistency index [Pa s^n]"
    );
    coeffs_.n = input::readPositive(c, "n", "flow behaviour index [-]");

    readLimits(c, coeffs_.n < 1);

    // Monotone in the shear rate: the supremum is at the floor (n <= 1)
    // or at infinite shear rate (n > 1)
    const double sup =
        coeffs_.n <= 1
      ? powerLawViscosity(coeffs_, limits_.gammaDotMin)
      : std::numeric_limits<double>::infinity();

    setMaxViscosity
    (
        c,
        sup,
        coeffs_.n > 1
      ? "n > 1, the viscosity grows without limit with the shear rate"
      : "n < 1 and gammaDotMin = 0, the viscosity is infinite at rest"
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::rheologyModels::powerLaw::viscosity
(
    const double gammaDot
) const
{
    const powerLawCoeffs& c = coeffs_;
    return regularisedViscosity
    (
        limits_,
        [&c](double g) { return powerLawViscosity(c, g); },
        gammaDot
    );
}


void Foam::slurry::rheologyModels::powerLaw::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const powerLawCoeffs c = coeffs_;
    const viscosityLimits lim = limits_;
    sweepViscosity
    (
        [c, lim](double g)
        {
            return regularisedViscosity
            (
                lim,
                [&c](double x) { return powerLawViscosity(c, x); },
                g
            );
        },
        gammaDot, mu, n
    );
}


void Foam::slurry::rheologyModels::powerLaw::writeInfo(Ostream& os) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "K", coeffs_.K, "[Pa s^n]");
    writeCoeff(os, "n", coeffs_.n, "[-]");
    writeLimits(os);
}


// ************************************************************************* //
