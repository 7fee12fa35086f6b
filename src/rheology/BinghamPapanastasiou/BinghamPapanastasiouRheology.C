/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "BinghamPapanastasiouRheology.H"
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
    defineTypeNameAndDebug(BinghamPapanastasiou, 0);
    addToRunTimeSelectionTable
    (
        rheologyModel,
        BinghamPapanastasiou,
        dictionary
    );
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::BinghamPapanastasiou::BinghamPapanastasiou
(
    const dictionary& dict
)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries(c, withLimitEntries({"muP", "tauY", "m"}));

    coeffs_.muP = input::readPositive(c, "muP", "plastic viscosity [Pa s]");
    coeffs_.tauY = input::readNonNegative(c, "tauY", "yield stress [Pa]");
    coeffs_.m = input::readPositive
    (
        c, "m", "Papanastasiou regularisation exponent [s]"
    );

    readLimits(c, false);

    // Decreasing in the shear rate: the supremum is at the floor
    setMaxViscosity
    (
        c,
        BinghamPapanastasiouViscosity(coeffs_, limits_.gammaDotMin),
        "never"
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::rheologyModels::BinghamPapanastasiou::viscosity
(
    const double gammaDot
) const
{
    const BinghamPapanastasiouCoeffs& c = coeffs_;
    return regularisedViscosity
    (
        limits_,
        [&c](double g) { return BinghamPapanastasiouViscosity(c, g); },
        gammaDot
    );
}


void Foam::slurry::rheologyModels::BinghamPapanastasiou::correct
(
    const double* gammaDot,
    double* mu,
    const std::size_t n
) const
{
    const BinghamPapanastasiouCoeffs c = coeffs_;
    const viscosityLimits lim = limits_;
    sweepViscosity
    (
        [c, lim](double g)
        {
            return regularisedViscosity
            (
                lim,
                [&c](double x) { return BinghamPapanastasiouViscosity(c, x); },
                g
            );
        },
        gammaDot, mu, n
    );
}


void Foam::slurry::rheologyModels::BinghamPapanastasiou::writeInfo
(
    Ostream& os
) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "muP", coeffs_.muP, "[Pa s]");
    writeCoeff(os, "tauY", coeffs_.tauY, "[Pa]");
    writeCoeff(os, "m", coeffs_.m, "[s]");
    writeLimits(os);
}


// ************************************************************************* //
