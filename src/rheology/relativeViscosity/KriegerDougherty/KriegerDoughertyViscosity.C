/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "KriegerDoughertyViscosity.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace relativeViscosityModels
{
    defineTypeNameAndDebug(KriegerDougherty, 0);
    addToRunTimeSelectionTable
    (
        relativeViscosityModel, KriegerDougherty, dictionary
    );
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::relativeViscosityModels::KriegerDougherty::KriegerDougherty
(
    const dictionary& coeffs
)
:
    phiMax_
    (
        (
            input::checkEntries(coeffs, {"phiMax", "intrinsicViscosity"}),
            input::readInRangeOrDefault
            (
                coeffs, "phiMax", 1e-3, 0.999, 0.58, "maximum packing [-]"
            )
        )
    ),
    intrinsic_
    (
        input::readPositiveOrDefault
        (
            coeffs, "intrinsicViscosity", 2.5, "intrinsic viscosity [-]"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::relativeViscosityModels::KriegerDougherty::writeInfo
(
    Ostream& os
) const
{
    os  << "(1 - phi/phiMax)^(-[eta] phiMax) (Krieger-Dougherty), phiMax "
        << phiMax_ << ", [eta] " << intrinsic_;
}


// ************************************************************************* //
