/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "NewtonianRheology.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{
    defineTypeNameAndDebug(Newtonian, 0);
    addToRunTimeSelectionTable(rheologyModel, Newtonian, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::rheologyModels::Newtonian::Newtonian(const dictionary& dict)
:
    rheologyModel()
{
    const dictionary& c = coeffsDict(dict, typeName);
    input::checkEntries(c, {"mu"});
    coeffs_.mu = input::readPositive(c, "mu", "dynamic viscosity [Pa s]");
    maxViscosity_ = coeffs_.mu;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::rheologyModels::Newtonian::correct
(
    const double*,
    double* mu,
    const std::size_t n
) const
{
    // The shear rate is not read: the caller may skip computing it
    const double mu0 = coeffs_.mu;

    #pragma omp parallel for schedule(static) if (n > 4096)
    for (std::size_t i = 0; i < n; ++i)
    {
        mu[i] = mu0;
    }
}


void Foam::slurry::rheologyModels::Newtonian::writeInfo(Ostream& os) const
{
    os  << "    rheologyModel   " << type() << nl;
    writeCoeff(os, "mu", coeffs_.mu, "[Pa s]");
}


// ************************************************************************* //
