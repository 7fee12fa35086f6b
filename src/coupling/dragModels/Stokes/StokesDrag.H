/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dragModels::Stokes

Description
    Stokes drag of a single sphere, for tests and analytic checks:
    \f[
        \mathbf{F} = 3 \pi \mu d\, \mathbf{u}_r, \qquad \beta = 3 \pi \mu d
    \f]
    with u_r = u_f - u_p the slip.  No fluid-fraction correction: eps and
    rhoF are ignored (but still checked by the checked calls).  Valid for a
    single sphere at Re below about 0.1 only; for a non-Newtonian carrier
    mu is the local apparent viscosity.

    Reference:
    \verbatim
        Stokes, G. G. (1851). On the effect of the internal friction of
        fluids on the motion of pendulums. Trans. Camb. Phil. Soc. 9, 8.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
        dragModel       Stokes;
    \endverbatim
    No coefficients: a 'StokesCoeffs' sub-dictionary, if present, must be
    empty.

SourceFiles
    StokesDragFormula.H
    StokesDrag.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_dragModels_Stokes_H
#define slurry_dragModels_Stokes_H

#include "formulaDragModel.H"
#include "StokesDragFormula.H"

namespace Foam
{
namespace slurry
{
namespace dragModels
{

//- The Stokes drag law: formulaDragModel with StokesFormula
typedef formulaDragModel<StokesFormula> Stokes;

} // End namespace dragModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
