/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CrossRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{
    defineTypeNameAndDebug(Cross, 0);
    addToRunTimeSelectionTable(rheologyModel, Cross, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::Cross::Cross(const dictionary& dict)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries
    (
        c,
        withLimitEntries({"mu0", "muInf", "lambda", "m"})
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
    coeffs_.m = input::readPositive(c, "m", "rate exponent [-]");

    readLimits(c, false);

    // Decreasing in the shear rate: the supremum is at the floor
    setMaxViscosity(c, CrossViscosity(coeffs_, limits_.gammaDotMin), "never");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::rheologyModels::Cross::viscosity
(
    const double gammaDot
) const
{
    const CrossCoeffs& c = coeffs_;
    return regularisedViscosity
    (
        limits_,
        [&c](double g) { return CrossViscosity(c, g); },
        gammaDot
    );
}


void Foam::slurry::rheologyModels::Cross::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const CrossCoeffs c = coeffs_;
    const viscosityLimits lim = limits_;
    sweepViscosity
    (
        [c, lim](double g)
        {
            return regularisedViscosity
            (
                lim,
                [&c](double x) { return CrossViscosity(c, x); },
                g
            );
        },
        gammaDot, mu, n
    );
}


void Foam::slurry::rheologyModels::Cross::writeInfo(Ostream& os) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "mu0", coeffs_.mu0, "[Pa s]");
    writeCoeff(os, "muInf", coeffs_.muInf, "[Pa s]");
    writeCoeff(os, "lambda", coeffs_.lambda, "[s]");
    writeCoeff(os, "m", coeffs_.m, "[-]");
    writeLimits(os);
}


// ************************************************************************* //
