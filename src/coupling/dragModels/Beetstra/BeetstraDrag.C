/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "BeetstraDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace dragModels
{
    defineTypeNameAndDebug(Beetstra, 0);
    addToRunTimeSelectionTable(dragModel, Beetstra, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::dragModels::Beetstra::Beetstra(const dictionary& dict)
:
    formulaDragModel<BeetstraFormula>()
{
    coeffsDict(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::dragModels::Beetstra::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (Beetstra, van der Hoef & Kuipers 2007)" << nl;
}


// ************************************************************************* //
