/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "EinsteinViscosity.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace relativeViscosityModels
{
    defineTypeNameAndDebug(Einstein, 0);
    addToRunTimeSelectionTable(relativeViscosityModel, Einstein, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::relativeViscosityModels::Einstein::Einstein
(
    const dictionary& coeffs
)
:
    intrinsic_
    (
        (
            input::checkEntries(coeffs, {"intrinsicViscosity"}),
            input::readPositiveOrDefault
            (
                coeffs, "intrinsicViscosity", 2.5, "intrinsic viscosity [-]"
            )
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::relativeViscosityModels::Einstein::writeInfo
(
    Ostream& os
) const
{
    os  << "1 + [eta] phi (Einstein), [eta] " << intrinsic_;
}


// ************************************************************************* //
