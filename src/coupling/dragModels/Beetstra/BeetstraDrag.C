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
    dragModel(),
    formula_()
{
    coeffsDict(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::dragModels::Beetstra::betaNoCheck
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


void Foam::slurry::dragModels::Beetstra::betaSweep
(
    const dragSweepInputs& in,
    double* beta
) const
{
    sweepDragBeta(formula_, in, beta);
}


void Foam::slurry::dragModels::Beetstra::forceSweep
(
    const dragSweepInputs& in,
    vec3* F
) const
{
    sweepDragForce(formula_, in, F);
}


void Foam::slurry::dragModels::Beetstra::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (Beetstra, van der Hoef & Kuipers 2007)" << nl;
}


// ************************************************************************* //
