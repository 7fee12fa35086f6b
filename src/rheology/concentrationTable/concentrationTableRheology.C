/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "concentrationTableRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"
#include "error.H"
#include "FixedList.H"
#include "List.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

defineTemplateTypeNameAndDebugWithName
(
    Foam::slurry::formulaRheology<Foam::slurry::concentrationTableFormula>,
    "concentrationTable",
    0
);

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{
    addToRunTimeSelectionTable(rheologyModel, concentrationTable, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::rheologyModels::concentrationTable::readTable
(
    const dictionary& coeffs
)
{
    const List<FixedList<scalar, 3>> rows
    (
        coeffs.get<List<FixedList<scalar, 3>>>("table", keyType::LITERAL)
    );

    if (rows.size() < 2)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'table' in dictionary " << coeffs.name() << " has "
            << rows.size() << " rows: at least 2 rows (c K n) are needed"
            << nl << exit(FatalIOError);
    }

    table_.clear();
    table_.reserve(rows.size());

    forAll(rows, i)
    {
        const concentrationPoint p{rows[i][0], rows[i][1], rows[i][2]};

        const char* problem = nullptr;
        if (!(p.c >= 0 && p.c <= 1))
        {
            problem = "the concentration c must be a mass fraction in [0, 1]";
        }
        else if (!(p.K > 0) || !std::isfinite(p.K))
        {
            problem = "the flow consistency index K [Pa s^n] must be > 0";
        }
        else if (!(p.n > 0) || !std::isfinite(p.n))
        {
            problem = "the flow behaviour index n [-] must be > 0";
        }
        else if (i > 0 && !(p.c > table_.back().c))
        {
            problem = "the concentrations c must increase strictly";
        }

        if (problem)
        {
            FatalIOErrorInFunction(coeffs)
                << "Row " << i + 1 << " (" << p.c << ' ' << p.K << ' '
                << p.n << ") of entry 'table' in dictionary "
                << coeffs.name() << ": " << problem << nl
                << exit(FatalIOError);
        }

        table_.push_back(p);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::concentrationTable::concentrationTable
(
    const dictionary& dict
)
:
    formulaRheology<concentrationTableFormula>(),
    table_(),
    concentration_(0),
    logK_(false),
    interpolationDefault_(true)
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries
    (
        c,
        withLimitEntries({"concentration", "table", "interpolation"})
    );

    readTable(c);

    concentration_ = input::readInRange
    (
        c, "concentration", 0, 1, "solids mass fraction [-]"
    );
    const double cLo = table_.front().c;
    const double cHi = table_.back().c;
    if (concentration_ < cLo || concentration_ > cHi)
    {
        FatalIOErrorInFunction(c)
            << "Entry 'concentration' in dictionary " << c.name() << " is "
            << concentration_ << ": outside the range [" << cLo << ", "
            << cHi << "] of entry 'table' (no extrapolation)" << nl
            << exit(FatalIOError);
    }

    interpolationDefault_ = !c.found("interpolation", keyType::LITERAL);
    if (!interpolationDefault_)
    {
        logK_ =
            input::readChoice(c, "interpolation", {"linear", "logK"})
         == "logK";
    }

    coeffs_ = interpolatePowerLawCoeffs
    (
        table_.data(), table_.size(), concentration_, logK_
    );

    setLimits(c);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::rheologyModels::concentrationTable::writeInfo
(
    Ostream& os
) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "concentration", concentration_, "[-]");
    os  << "    interpolation   " << (logK_ ? "logK" : "linear")
        << (interpolationDefault_ ? " (default)" : "") << nl
        << "    table           " << label(table_.size())
        << " points, c in [" << table_.front().c << ", "
        << table_.back().c << "]" << nl;
    writeCoeff(os, "K", coeffs_.K, "[Pa s^n] (interpolated)");
    writeCoeff(os, "n", coeffs_.n, "[-] (interpolated)");
    writeLimits(os);
}


// ************************************************************************* //
