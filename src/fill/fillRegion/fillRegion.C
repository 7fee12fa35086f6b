/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fillRegion.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(fillRegion, 0);
    defineRunTimeSelectionTable(fillRegion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::fillRegion::fillRegion
(
    const dictionary& dict,
    const fillDomain& domain
)
:
    dict_(dict),
    domain_(domain)
{}


// ************************************************************************* //
