/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Stokes drag of a single sphere, as an inline function (no OpenFOAM
    types), with no fluid-fraction correction (eps is ignored):
    \f[
        \mathbf{F} = 3 \pi \mu d\, \mathbf{u}_r, \qquad \beta = 3 \pi \mu d
    \f]
    Exact for a sphere at Re -> 0 in an unbounded fluid; for tests and
    analytic checks (use it only for Re below about 0.1).

    Reference:
    \verbatim
        Stokes, G. G. (1851). On the effect of the internal friction of
        fluids on the motion of pendulums. Trans. Camb. Phil. Soc. 9, 8.
    \endverbatim

SourceFiles
    StokesDragFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_StokesDragFormula_H
#define slurry_StokesDragFormula_H

#include "dragLaw.H"

namespace Foam
{
namespace slurry
{

//- The Stokes drag coefficient beta = 3 pi mu d [kg/s], F = beta u_r
struct StokesFormula
{
    double operator()
    (
        const double d,
        const double,
        const double,
        const double mu,
        const double
    ) const
    {
        return 3*dragLaw::pi*mu*d;
    }
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
