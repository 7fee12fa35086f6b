/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The speed of sound of a weakly compressible liquid that keeps its
    density variation at delta = Ma^2 for a flow of velocity V across a
    length L (Morris, Fox & Zhu 1997, eq. 3.2):
    \f[
        c_0^2 = \max\left(\frac{V^2}{\delta}, \frac{\nu V}{L\delta},
                          \frac{g H}{\delta}\right)
    \f]
    the inertial, viscous and hydrostatic bounds (nu the kinematic
    viscosity at the flow's shear rate V/L, H the liquid's height along
    gravity).  The inertial bound alone is the paper's c0 = 10 V (Ma 0.1);
    a slow viscous flow needs the viscous one, which falls only as the
    square root of V.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_flowSoundSpeed_H
#define slurry_flowSoundSpeed_H

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace slurry
{

//- Which bound sets the speed of sound
enum class soundSpeedBound { inertial, viscous, hydrostatic };


inline double flowSoundSpeed
(
    const double V,
    const double L,
    const double mach,
    const double nu,
    const double gH,
    soundSpeedBound& bound
)
{
    const double inertial = V*V;
    const double viscous = nu*V/L;
    const double hydrostatic = gH;
    double c2 = inertial;
    bound = soundSpeedBound::inertial;
    if (viscous > c2)
    {
        c2 = viscous;
        bound = soundSpeedBound::viscous;
    }
    if (hydrostatic > c2)
    {
        c2 = hydrostatic;
        bound = soundSpeedBound::hydrostatic;
    }
    return std::sqrt(c2)/mach;
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
