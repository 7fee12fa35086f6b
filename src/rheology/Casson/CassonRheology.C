/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CassonRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{
    defineTypeNameAndDebug(Casson, 0);
    addToRunTimeSelectionTable(rheologyModel, Casson, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::Casson::Casson(const dictionary& dict)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries(c, withLimitEntries({"tauY", "muC", "m"}));

    coeffs_.tauY = input::readNonNegative(c, "tauY", "yield stress [Pa]");
    coeffs_.muC = input::readPositive(c, "muC", "Casson viscosity [Pa s]");
    coeffs_.m = input::readPositive
    (
        c, "m", "Papanastasiou regularisation exponent [s]"
    );

    readLimits(c, false);

    // Decreasing in the shear rate: the supremum is at the floor
    setMaxViscosity(c, CassonViscosity(coeffs_, limits_.gammaDotMin), "never");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::rheologyModels::Casson::viscosity
(
    const double gammaDot
) const
{
    const CassonCoeffs& c = coeffs_;
    return regularisedViscosity
    (
        limits_,
        [&c](double g) { return CassonViscosity(c, g); },
        gammaDot
    );
}


void Foam::slurry::rheologyModels::Casson::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const CassonCoeffs c = coeffs_;
    const viscosityLimits lim = limits_;
    sweepViscosity
    (
        [c, lim](double g)
        {
            return regularisedViscosity
            (
                lim,
                [&c](double x) { return CassonViscosity(c, x); },
                g
            );
        },
        gammaDot, mu, n
    );
}


void Foam::slurry::rheologyModels::Casson::writeInfo(Ostream& os) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "tauY", coeffs_.tauY, "[Pa]");
    writeCoeff(os, "muC", coeffs_.muC, "[Pa s]");
    writeCoeff(os, "m", coeffs_.m, "[s]");
    writeLimits(os);
}


// ************************************************************************* //
