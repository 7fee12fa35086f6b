/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ErgunWenYuDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "inputChecks.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace dragModels
{
    defineTypeNameAndDebug(ErgunWenYu, 0);
    addToRunTimeSelectionTable(dragModel, ErgunWenYu, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::dragModels::ErgunWenYu::ErgunWenYu(const dictionary& dict)
:
    formulaDragModel<ErgunWenYuFormula>(),
    epsSwitchDefault_(true)
{
    const dictionary& c = coeffsDict(dict, typeName, {"epsSwitch"});

    if (c.found("epsSwitch", keyType::LITERAL))
    {
        epsSwitchDefault_ = false;
        formula_.epsSwitch = input::readInRange
        (
            c, "epsSwitch", 0, 1, "fluid fraction of the Ergun/Wen-Yu switch"
        );
        if (!(formula_.epsSwitch > 0))
        {
            FatalIOErrorInFunction(c)
                << "Entry 'epsSwitch' in dictionary " << c.name()
                << " is 0: the fluid fraction of the Ergun/Wen-Yu switch"
                << " must be in (0, 1]" << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::dragModels::ErgunWenYu::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (Ergun below epsSwitch, Wen-Yu above)" << nl;
    writeCoeff(os, "epsSwitch", formula_.epsSwitch, "[-]", epsSwitchDefault_);
}


// ************************************************************************* //
