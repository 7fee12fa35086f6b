/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "inputChecks.H"
#include "error.H"
#include "IOstreams.H"

#include <cmath>
#include <cstring>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Empty string if the argument is valid, else what it must be
const char* badArgument(const char* arg, const double value)
{
    if (!std::isfinite(value))
    {
        return "finite";
    }
    if (std::strcmp(arg, "eps") == 0)
    {
        return (value > 0 && value <= 1) ? "" : "in (0, 1]";
    }
    if (std::strcmp(arg, "magUr") == 0)
    {
        return value >= 0 ? "" : ">= 0";
    }
    return value > 0 ? "" : "> 0";
}

} // End anonymous namespace


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

const Foam::dictionary& Foam::slurry::dragModel::coeffsDict
(
    const dictionary& dict,
    const word& modelType,
    const wordList& valid
)
{
    const dictionary* c =
        dict.findDict(modelType + "Coeffs", keyType::LITERAL);

    if (!c)
    {
        return dictionary::null;
    }

    input::checkEntries(*c, valid);
    return *c;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::dragModel::checkArguments
(
    const double d,
    const double eps,
    const double rhoF,
    const double mu,
    const double magUr,
    const label particle
) const
{
    const struct { const char* name; double value; const char* what; }
    args[] =
    {
        {"d", d, "particle diameter [m]"},
        {"eps", eps, "fluid fraction [-]"},
        {"rhoF", rhoF, "fluid density [kg/m^3]"},
        {"mu", mu, "(apparent) dynamic viscosity [Pa s]"},
        {"magUr", magUr, "slip speed |u_f - u_p| [m/s]"}
    };

    for (const auto& a : args)
    {
        const char* expected = badArgument(a.name, a.value);
        if (*expected)
        {
            FatalErrorInFunction
                << "dragModel " << type() << ": the " << a.what << ' '
                << a.name << " = " << a.value;
            if (particle >= 0)
            {
                FatalError
                    << " (particle " << particle << " of the sweep)";
            }
            FatalError
                << " must be " << expected << nl << exit(FatalError);
        }
    }
}


double Foam::slurry::dragModel::beta
(
    const double d, const double eps, const double rhoF,
    const double mu, const double magUr
) const
{
    checkArguments(d, eps, rhoF, mu, magUr);
    return betaNoCheck(d, eps, rhoF, mu, magUr);
}


Foam::slurry::vec3 Foam::slurry::dragModel::force
(
    const double d,
    const double eps,
    const double rhoF,
    const double mu,
    const vec3& ur
) const
{
    return beta(d, eps, rhoF, mu, ur.norm())*ur;
}


void Foam::slurry::dragModel::checkSweepInputs
(
    const dragSweepInputs& in
) const
{
    if (in.n && !(in.d && in.eps && in.rhoF && in.mu && in.ur))
    {
        FatalErrorInFunction
            << "dragModel " << type() << ": a null input array for "
            << in.n << " particles" << nl << exit(FatalError);
    }

    for (std::size_t i = 0; i < in.n; ++i)
    {
        checkArguments
        (
            in.d[i], in.eps[i], in.rhoF[i], in.mu[i], in.ur[i].norm(),
            label(i)
        );
    }
}


// ************************************************************************* //
