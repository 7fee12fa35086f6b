/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "HerschelBulkleyRheology.H"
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
    defineTypeNameAndDebug(HerschelBulkley, 0);
    addToRunTimeSelectionTable(rheologyModel, HerschelBulkley, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::HerschelBulkley::HerschelBulkley
(
    const dictionary& dict
)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries(c, withLimitEntries({"tauY", "K", "n", "m"}));

    coeffs_.tauY = input::readNonNegative(c, "tauY", "yield stress [Pa]");
    coeffs_.K = input::readPositive
    (
        c, "K", "flow consistency index [Pa s^n]"
    );
    coeffs_.n = input::readPositive(c, "n", "flow behaviour index [-]");
    coeffs_.m = input::readPositive
    (
        c, "m", "Papanastasiou regularisation exponent [s]"
    );

    readLimits(c, coeffs_.n < 1);

    // n <= 1: both terms decrease with the shear rate, the supremum is at
    // the floor; n > 1: the power-law term grows without limit
    const double sup =
        coeffs_.n <= 1
      ? HerschelBulkleyViscosity(coeffs_, limits_.gammaDotMin)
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

double Foam::slurry::rheologyModels::HerschelBulkley::viscosity
(
    const double gammaDot
) const
{
    const HerschelBulkleyCoeffs& c = coeffs_;
    return regularisedViscosity
    (
        limits_,
        [&c](double g) { return HerschelBulkleyViscosity(c, g); },
        gammaDot
    );
}


void Foam::slurry::rheologyModels::HerschelBulkley::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const HerschelBulkleyCoeffs c = coeffs_;
    const viscosityLimits lim = limits_;
    sweepViscosity
    (
        [c, lim](double g)
        {
            return regularisedViscosity
            (
                lim,
                [&c](double x) { return HerschelBulkleyViscosity(c, x); },
                g
            );
        },
        gammaDot, mu, n
    );
}


void Foam::slurry::rheologyModels::HerschelBulkley::writeInfo
(
    Ostream& os
) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "tauY", coeffs_.tauY, "[Pa]");
    writeCoeff(os, "K", coeffs_.K, "[Pa s^n]");
    writeCoeff(os, "n", coeffs_.n, "[-]");
    writeCoeff(os, "m", coeffs_.m, "[s]");
    writeLimits(os);
}


// ************************************************************************* //
