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


//- Dynamic viscosity [Pa s]: independent of the shear rate
inline double NewtonianViscosity(const NewtonianCoeffs& c, double)
{
    return c.mu;
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
