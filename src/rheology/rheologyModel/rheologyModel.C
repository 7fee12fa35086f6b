/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "rheologyModel.H"
#include "formulaCoeffsIO.H"
#include "inputChecks.H"
#include "error.H"
#include "IOstreams.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(rheologyModel, 0);
    defineRunTimeSelectionTable(rheologyModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModel::rheologyModel()
:
    limits_(),
    gammaDotMinDefault_(true),
    muMinDefault_(true),
    muMaxDefault_(true),
    maxViscosity_(0)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

const Foam::dictionary& Foam::slurry::rheologyModel::coeffsDict
(
    const dictionary& dict,
    const word& modelType
)
{
    return input::subDict(dict, modelType + "Coeffs");
}


Foam::wordList Foam::slurry::rheologyModel::withLimitEntries
(
    const wordList& modelEntries
)
{
    wordList valid(modelEntries);
    valid.append(wordList({"gammaDotMin", "muMin", "muMax"}));
    return valid;
}


void Foam::slurry::rheologyModel::readLimits
(
    const dictionary& coeffs,
    const bool singularAtRest
)
{
    const bool hasGammaDotMin = coeffs.found("gammaDotMin", keyType::LITERAL);
    const bool hasMuMin = coeffs.found("muMin", keyType::LITERAL);
    const bool hasMuMax = coeffs.found("muMax", keyType::LITERAL);

    gammaDotMinDefault_ = !hasGammaDotMin;
    muMinDefault_ = !hasMuMin;
    muMaxDefault_ = !hasMuMax;

    limits_ = viscosityLimits();

    if (hasGammaDotMin)
    {
        limits_.gammaDotMin = input::readNonNegative
        (
            coeffs, "gammaDotMin", "shear-rate floor [1/s]"
        );
    }
    else if (singularAtRest && !hasMuMax)
    {
        limits_.gammaDotMin = defaultGammaDotMin;
    }

    if (hasMuMin)
    {
        limits_.muMin = input::readNonNegative
        (
            coeffs, "muMin", "lower viscosity limit [Pa s]"
        );
    }
    if (hasMuMax)
    {
        limits_.muMax = input::readPositive
        (
            coeffs, "muMax", "upper viscosity limit [Pa s]"
        );
    }

    if (limits_.muMin > limits_.muMax)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entries 'muMin' (" << limits_.muMin << ") and 'muMax' ("
            << limits_.muMax << ") in dictionary " << coeffs.name()
            << ": muMin must not exceed muMax" << nl
            << exit(FatalIOError);
    }
}


void Foam::slurry::rheologyModel::setMaxViscosity
(
    const dictionary& coeffs,
    const double supFormula,
    const char* whyUnbounded
)
{
    maxViscosity_ = limitedViscosity(limits_, supFormula);

    if (!std::isfinite(maxViscosity_))
    {
        FatalIOErrorInFunction(coeffs)
            << "The viscosity of the " << type() << " model (dictionary "
            << coeffs.name() << ") is unbounded: " << whyUnbounded << nl
            << "Give the entry 'muMax' (upper viscosity limit [Pa s])"
            << " or a shear-rate floor 'gammaDotMin' > 0 where it applies"
            << nl << exit(FatalIOError);
    }
}


void Foam::slurry::rheologyModel::writeLimits(Ostream& os) const
{
    writeCoeff
    (
        os, "gammaDotMin", limits_.gammaDotMin, "[1/s]", gammaDotMinDefault_
    );
    writeCoeff(os, "muMin", limits_.muMin, "[Pa s]", muMinDefault_);
    writeCoeff(os, "muMax", limits_.muMax, "[Pa s]", muMaxDefault_);
    writeCoeff(os, "maxViscosity", maxViscosity_, "[Pa s]");
}


// ************************************************************************* //
