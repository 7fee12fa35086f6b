/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dragModels::ErgunWenYu

Description
    Gidaspow (1994) drag: Ergun (1952) for eps < epsSwitch, Wen & Yu
    (1966) above.  On one particle, F = beta u_r with u_r = u_f - u_p the
    INTERSTITIAL slip, phi = 1 - eps, V = pi d^3/6, A = pi d^2/4 and
    Re = eps rhoF d |u_r|/mu:
    \f[
        \beta_{Ergun} = V \left( \frac{150 \phi \mu}{\varepsilon d^2}
              + \frac{1.75 \rho_f |\mathbf{u}_r|}{d} \right),
        \qquad
        \beta_{WenYu} = \tfrac12 \rho_f A\, \varepsilon^{2}
              \varepsilon^{-3.65}\, C_d |\mathbf{u}_r|
    \f]
    \f[
        C_d = \frac{24}{Re}\left(1 + 0.15 Re^{0.687}\right) \;(Re < 1000),
        \qquad 0.44 \;(Re \ge 1000)
    \f]
    These are the two-fluid exchange coefficients K (per unit volume) of
    Gidaspow times V/phi, i.e. the drag alone, used with -V_p grad(p).
    The Wen-Yu branch is Di Felice's form with chi = 3.65 and the
    Schiller-Naumann Cd; eps^2 again converts |u_r| u_r to the superficial
    slip.  The switch is discontinuous (15 % at eps = 0.8, Re -> 0).
    For a non-Newtonian carrier mu is the local apparent viscosity.

    References:
    \verbatim
        Gidaspow, D. (1994). Multiphase Flow and Fluidization. Academic
        Press, San Diego.
        Ergun, S. (1952). Fluid flow through packed columns. Chem. Eng.
        Prog. 48, 89-94.
        Wen, C. Y., & Yu, Y. H. (1966). Mechanics of fluidization. Chem.
        Eng. Prog. Symp. Ser. 62, 100-111.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
        dragModel       ErgunWenYu;

        ErgunWenYuCoeffs            // optional
        {
            epsSwitch   0.8;        // Ergun below, Wen-Yu at and above [-]
        }
    \endverbatim

    \table
        Property  | Description                        | Required | Default
        epsSwitch | fluid fraction of the switch, (0, 1] | no     | 0.8
    \endtable

SourceFiles
    ErgunWenYuDragFormula.H
    ErgunWenYuDrag.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_dragModels_ErgunWenYu_H
#define slurry_dragModels_ErgunWenYu_H

#include "formulaDragModel.H"
#include "ErgunWenYuDragFormula.H"

namespace Foam
{
namespace slurry
{
namespace dragModels
{

//- The ErgunWenYu drag law: formulaDragModel with ErgunWenYuFormula
typedef formulaDragModel<ErgunWenYuFormula> ErgunWenYu;

} // End namespace dragModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
