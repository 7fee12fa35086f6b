/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Newtonian viscosity as an inline function of a POD struct (no OpenFOAM
    types): \f$ \mu(\dot\gamma) = \mu \f$.

See also
    Foam::slurry::rheologyModels::Newtonian

SourceFiles
    NewtonianFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_NewtonianFormula_H
#define slurry_NewtonianFormula_H

#include "formulaCoeff.H"

namespace Foam
{
namespace slurry
{

//- Coefficients of the Newtonian model
struct NewtonianCoeffs
{
    //- Dynamic viscosity [Pa s]
    double mu;
};


//- The Newtonian law for formulaRheology
struct NewtonianFormula
{
    //- Dynamic viscosity [Pa s]: independent of the shear rate
    static double viscosity(const NewtonianCoeffs& c, const double)
    {
        return c.mu;
    }

    static constexpr bool regularised = false;

    static constexpr formulaCoeffs<NewtonianCoeffs, 1> entries
    {{
        {
            "mu", &NewtonianCoeffs::mu, coeffRange::positive,
            "dynamic viscosity [Pa s]", "[Pa s]"
        }
    }};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
