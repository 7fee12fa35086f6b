/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dragModels::DiFelice

Description
    Di Felice (1994) drag with the Dallavalle single-sphere drag
    coefficient, the law of Chen, Glowinski & Wheeler (2020, eqs 19-20) and
    of Robinson, Ramaioli & Luding (2014), and the documented choice:
    \f[
        \mathbf{F} = \tfrac12 C_d(Re) \rho_f \frac{\pi d^2}{4}
                     \varepsilon^2 |\mathbf{u}_r| \mathbf{u}_r
                     \varepsilon^{-\chi(Re)},
        \quad C_d = \left(0.63 + \frac{4.8}{\sqrt{Re}}\right)^2,
        \quad \chi = 3.7 - 0.65 \exp\left(-\frac{(1.5 - \log_{10} Re)^2}{2}
                     \right)
    \f]
    with u_r = u_f - u_p the INTERSTITIAL slip and
    Re = eps rhoF d |u_r|/mu.  eps^2 sits next to |u_r| u_r: it turns the
    interstitial slip into the superficial one, eps^2 |u_r| u_r =
    |U_s| U_s with U_s = eps u_r, on which Di Felice's correlation is
    built (Cd and Re are on U_s as well).  As a drag coefficient:
    \f[
        \beta = \tfrac12 \rho_f \frac{\pi d^2}{4}\, \varepsilon^{2-\chi}
                \, C_d |\mathbf{u}_r|
    \f]
    At eps = 1 it is the single-sphere Dallavalle drag.  At Re -> 0,
    Cd -> 23.04/Re, so the drag tends to 23.04/24 = 0.96 of Stokes drag
    (a single sphere's terminal velocity is 4.2 % above Stokes there).
    chi has its minimum 3.05 at Re = 10^1.5 and tends to 3.7 at low and
    high Re.  Used with -V_p grad(p) and a pressure carrying the mixture
    weight, it reproduces Richardson-Zaki hindered settling (exponents
    chi + 1 at low Re and (chi + 1)/2 at high Re, i.e. 4.7 and 2.35).

    For a non-Newtonian carrier mu is the local apparent viscosity.

    References:
    \verbatim
        Di Felice, R. (1994). The voidage function for fluid-particle
        interaction systems. Int. J. Multiphase Flow 20(1), 153-159.
        Dallavalle, J. M. (1948). Micromeritics. Pitman, New York.
        Chen, W., Glowinski, D., & Wheeler, C. (2020). Modelling mineral
        slurries using coupled discrete element method and smoothed
        particle hydrodynamics. Powder Technology.
        Robinson, M., Ramaioli, M., & Luding, S. (2014). Fluid-particle
        flow simulations using two-way-coupled mesoscale SPH-DEM and
        validation. Int. J. Multiphase Flow 59, 121-134.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
        dragModel       DiFelice;
    \endverbatim
    No coefficients: a 'DiFeliceCoeffs' sub-dictionary, if present, must
    be empty.

SourceFiles
    DiFeliceDragFormula.H
    DiFeliceDrag.C (registration)

\*---------------------------------------------------------------------------*/

#ifndef slurry_dragModels_DiFelice_H
#define slurry_dragModels_DiFelice_H

#include "formulaDragModel.H"
#include "DiFeliceDragFormula.H"

namespace Foam
{
namespace slurry
{
namespace dragModels
{

//- The DiFelice drag law: formulaDragModel with DiFeliceFormula
typedef formulaDragModel<DiFeliceFormula> DiFelice;

} // End namespace dragModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
