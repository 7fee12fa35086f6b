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
    dragModel(),
    formula_()
{
    coeffsDict(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::dragModels::Stokes::betaNoCheck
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


void Foam::slurry::dragModels::Stokes::betaSweep
(
    const dragSweepInputs& in,
    double* beta
) const
{
    sweepDragBeta(formula_, in, beta);
}


void Foam::slurry::dragModels::Stokes::forceSweep
(
    const dragSweepInputs& in,
    vec3* F
) const
{
    sweepDragForce(formula_, in, F);
}


void Foam::slurry::dragModels::Stokes::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (3 pi mu d, no eps correction)" << nl;
}


// ************************************************************************* //
