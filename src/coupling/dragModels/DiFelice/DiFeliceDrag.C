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
    dragModel(),
    formula_()
{
    coeffsDict(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::dragModels::DiFelice::betaNoCheck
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


void Foam::slurry::dragModels::DiFelice::betaSweep
(
    const dragSweepInputs& in,
    double* beta
) const
{
    sweepDragBeta(formula_, in, beta);
}


void Foam::slurry::dragModels::DiFelice::forceSweep
(
    const dragSweepInputs& in,
    vec3* F
) const
{
    sweepDragForce(formula_, in, F);
}


void Foam::slurry::dragModels::DiFelice::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (Dallavalle Cd, Di Felice chi(Re))" << nl;
}


// ************************************************************************* //
