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

    Reference: in StokesDrag.H.

SourceFiles
    StokesDragFormula.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_StokesDragFormula_H
#define slurry_StokesDragFormula_H

#include "dragLaw.H"
#include "formulaCoeff.H"


namespace Foam
{
namespace slurry
{

//- The Stokes drag coefficient beta = 3 pi mu d [kg/s], F = beta u_r
struct StokesFormula
{
    double operator()
    (
        const double d, const double, const double,
        const double mu, const double
    ) const
    {
        return 3*dragLaw::pi*mu*d;
    }

    static constexpr formulaCoeffs<StokesFormula, 0> entries{};
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
