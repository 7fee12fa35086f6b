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
    dragModel(),
    formula_(),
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

double Foam::slurry::dragModels::ErgunWenYu::betaNoCheck
(
    const double d,
    const double eps,
    const double rhoF,
    const double mu,
    const double magUr
) const
{
    return formula_(d, eps, rhoF, mu, magUr);
}


void Foam::slurry::dragModels::ErgunWenYu::betaSweep
(
    const dragSweepInputs& in,
    double* beta
) const
{
    sweepDragBeta(formula_, in, beta);
}


void Foam::slurry::dragModels::ErgunWenYu::forceSweep
(
    const dragSweepInputs& in,
    vec3* F
) const
{
    sweepDragForce(formula_, in, F);
}


void Foam::slurry::dragModels::ErgunWenYu::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (Ergun below epsSwitch, Wen-Yu above)" << nl;
    writeCoeff(os, "epsSwitch", formula_.epsSwitch, "[-]", epsSwitchDefault_);
}


// ************************************************************************* //
