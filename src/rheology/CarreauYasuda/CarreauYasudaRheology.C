/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CarreauYasudaRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"
#include "error.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{
    defineTypeNameAndDebug(CarreauYasuda, 0);
    addToRunTimeSelectionTable(rheologyModel, CarreauYasuda, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::CarreauYasuda::CarreauYasuda
(
    const dictionary& dict
)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries
    (
        c,
        withLimitEntries({"mu0", "muInf", "lambda", "n", "a"})
    );

    coeffs_.mu0 = input::readPositive
    (
        c, "mu0", "zero-shear viscosity [Pa s]"
    );
    coeffs_.muInf = input::readNonNegative
    (
        c, "muInf", "infinite-shear viscosity [Pa s]"
    );
    if (coeffs_.muInf > coeffs_.mu0)
    {
        FatalIOErrorInFunction(c)
            << "Entry 'muInf' in dictionary " << c.name() << " is "
            << coeffs_.muInf << ": the infinite-shear viscosity must not"
            << " exceed the zero-shear viscosity 'mu0' (" << coeffs_.mu0
            << ")" << nl << exit(FatalIOError);
    }
    coeffs_.lambda = input::readPositive(c, "lambda", "time constant [s]");
    coeffs_.n = input::readPositive(c, "n", "power-law index [-]");
    aDefault_ = !c.found("a", keyType::LITERAL);
    coeffs_.a = input::readPositiveOrDefault
    (
        c, "a", 2, "transition exponent [-]"
    );

    readLimits(c, false);

    // n <= 1 (or mu0 = muInf): decreasing, the supremum is at the floor;
    // n > 1: grows without limit
    const double sup =
        coeffs_.n <= 1 || coeffs_.mu0 == coeffs_.muInf
      ? CarreauYasudaViscosity(coeffs_, limits_.gammaDotMin)
      : std::numeric_limits<double>::infinity();

    setMaxViscosity
    (
        c,
        sup,
        "n > 1, the viscosity grows without limit with the shear rate"
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::rheologyModels::CarreauYasuda::viscosity
(
    const double gammaDot
) const
{
    const CarreauYasudaCoeffs& c = coeffs_;
    return regularisedViscosity
    (
        limits_,
        [&c](double g) { return CarreauYasudaViscosity(c, g); },
        gammaDot
    );
}


void Foam::slurry::rheologyModels::CarreauYasuda::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const CarreauYasudaCoeffs c = coeffs_;
    const viscosityLimits lim = limits_;
    sweepViscosity
    (
        [c, lim](double g)
        {
            return regularisedViscosity
            (
                lim,
                [&c](double x) { return CarreauYasudaViscosity(c, x); },
                g
            );
        },
        gammaDot, mu, n
    );
}


void Foam::slurry::rheologyModels::CarreauYasuda::writeInfo
(
    Ostream& os
) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "mu0", coeffs_.mu0, "[Pa s]");
    writeCoeff(os, "muInf", coeffs_.muInf, "[Pa s]");
    writeCoeff(os, "lambda", coeffs_.lambda, "[s]");
    writeCoeff(os, "n", coeffs_.n, "[-]");
    writeCoeff(os, "a", coeffs_.a, "[-]", aDefault_);
    writeLimits(os);
}


// ************************************************************************* //
