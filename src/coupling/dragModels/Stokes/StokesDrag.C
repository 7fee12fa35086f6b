/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "StokesDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace dragModels
{
    defineTypeNameAndDebug(Stokes, 0);
    addToRunTimeSelectionTable(dragModel, Stokes, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::dragModels::Stokes::Stokes(const dictionary& dict)
:
    formulaDragModel<StokesFormula>()
{
    coeffsDict(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::dragModels::Stokes::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (3 pi mu d, no eps correction)" << nl;
}


// ************************************************************************* //
