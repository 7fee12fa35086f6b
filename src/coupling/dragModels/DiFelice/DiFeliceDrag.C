/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "DiFeliceDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace dragModels
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragModel, DiFelice, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::dragModels::DiFelice::DiFelice(const dictionary& dict)
:
    formulaDragModel<DiFeliceFormula>()
{
    coeffsDict(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::dragModels::DiFelice::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (Dallavalle Cd, Di Felice chi(Re))" << nl;
}


// ************************************************************************* //
