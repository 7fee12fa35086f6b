/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::Newtonian

Description
    Newtonian fluid: a constant dynamic viscosity,
    \f[
        \mu(\dot\gamma) = \mu
    \f]
    e.g. water at 25 C, 8.9e-4 Pa s (the paper's Newtonian setting, Chen,
    Glowinski & Wheeler 2020, Table 2).  isNewtonian() is true, so the SPH
    solver skips the shear-rate pass.  No regularisation entries (the
    viscosity is bounded by itself: maxViscosity = mu).

    Reference: Chen, Glowinski & Wheeler (2020), cited in full in
    concentrationTable.

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   Newtonian;

        NewtonianCoeffs
        {
            mu      8.9e-4;     // dynamic viscosity [Pa s]
        }
    \endverbatim

    \table
        Property | Description                     | Required | Default
        mu       | dynamic viscosity [Pa s], > 0   | yes      |
    \endtable

SourceFiles
    NewtonianFormula.H
    NewtonianRheology.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_Newtonian_H
#define slurry_rheologyModels_Newtonian_H

#include "formulaRheology.H"
#include "NewtonianFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

//- The Newtonian model: formulaRheology of NewtonianFormula
typedef formulaRheology<NewtonianFormula> Newtonian;

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
