/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "BoyerHydrodynamicViscosity.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace relativeViscosityModels
{
    defineTypeNameAndDebug(BoyerHydrodynamic, 0);
    addToRunTimeSelectionTable
    (
        relativeViscosityModel, BoyerHydrodynamic, dictionary
    );
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::relativeViscosityModels::BoyerHydrodynamic::BoyerHydrodynamic
(
    const dictionary& coeffs
)
:
    phiMax_
    (
        (
            input::checkEntries(coeffs, {"phiMax"}),
            input::readInRangeOrDefault
            (
                coeffs, "phiMax", 1e-3, 0.999, 0.585, "jamming fraction [-]"
            )
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::relativeViscosityModels::BoyerHydrodynamic::writeInfo
(
    Ostream& os
) const
{
    os  << "1 + 2.5 phi/(1 - phi/phiMax) (Boyer, Guazzelli & Pouliquen 2011,"
        << " hydrodynamic part), phiMax " << phiMax_;
}


// ************************************************************************* //
