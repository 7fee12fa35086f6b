/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dragModels::Beetstra

Description
    Beetstra, van der Hoef & Kuipers (2007) drag for monodisperse spheres,
    fitted to lattice-Boltzmann data of random arrays for
    0 <= phi = 1 - eps <= 0.6 and Re <= 1000:
    \f[
        \mathbf{F} = 3\pi\mu d\, \varepsilon\, \hat F(\phi, Re)\,
                     \mathbf{u}_r,
        \qquad Re = \frac{\varepsilon \rho_f d |\mathbf{u}_r|}{\mu}
    \f]
    \f[
        \hat F = \frac{10\phi}{(1-\phi)^2}
          + (1-\phi)^2 (1 + 1.5\sqrt{\phi})
          + \frac{0.413\, Re}{24 (1-\phi)^2}
            \frac{(1-\phi)^{-1} + 3\phi(1-\phi) + 8.4 Re^{-0.343}}
                 {1 + 10^{3\phi} Re^{-(1+4\phi)/2}}
    \f]
    u_r = u_f - u_p is the INTERSTITIAL slip; eps u_r = U_s, so the
    prefactor 3 pi mu d eps is the Stokes drag on the superficial slip and
    F^ its correction.  F is the drag alone (used with -V_p grad(p)).
    At phi = 0 and Re -> 0 it is Stokes drag exactly; at phi = 0 and high
    Re, Cd -> 0.413.  For a non-Newtonian carrier mu is the local apparent
    viscosity.

    Reference:
    \verbatim
        Beetstra, R., van der Hoef, M. A., & Kuipers, J. A. M. (2007).
        Drag force of intermediate Reynolds number flow past mono- and
        bidisperse arrays of spheres. AIChE J. 53(2), 489-501.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
        dragModel       Beetstra;
    \endverbatim
    No coefficients: a 'BeetstraCoeffs' sub-dictionary, if present, must
    be empty.

SourceFiles
    BeetstraDragFormula.H
    BeetstraDrag.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_dragModels_Beetstra_H
#define slurry_dragModels_Beetstra_H

#include "formulaDragModel.H"
#include "BeetstraDragFormula.H"

namespace Foam
{
namespace slurry
{
namespace dragModels
{

//- The Beetstra drag law: formulaDragModel with BeetstraFormula
typedef formulaDragModel<BeetstraFormula> Beetstra;

} // End namespace dragModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
