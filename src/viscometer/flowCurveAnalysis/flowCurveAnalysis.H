/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    Flow curve of a coaxial-cylinder viscometer from its steady bob torque
    M [N m] at N bob speeds (rpm): per speed the angular speed Omega, the
    shear stress at the bob \f$ \tau_i = M/(2 \pi L R_i^2) \f$ (exact for
    any fluid), the shear rate at the bob and the apparent viscosity
    \f$ \eta = \tau_i/\dot\gamma_i \f$.  Two shear-rate methods
    (couetteRelations.H):
      - newtonian: Margules, \f$ 2 \Omega \delta^2/(\delta^2 - 1) \f$,
        exact only for a Newtonian fluid (for n = 0.3 in the DIN gap it is
        16 % low);
      - krieger: the power-law relation
        \f$ 2 \Omega/(n (1 - \delta^{-2/n})) \f$ with n the local slope
        \f$ d \ln M/d \ln \Omega \f$ of the measured curve: exact for a
        power-law fluid at any n, a close approximation for a general
        fluid whose slope varies slowly.

    The local slope is taken on the speeds sorted in ascending order, by
    the three-point central difference in ln Omega (weighted for unequal
    steps: exact when ln M is linear or quadratic in ln Omega) and by the
    one-sided difference at the lowest and highest speed.  Rows at the
    same speed (e.g. an up and a down ramp) share one slope, taken on
    their mean ln M.  The slope is reported for both methods.

    Stops with a FatalError for fewer than 2 rows or 2 distinct speeds,
    for a speed or torque that is not finite and > 0, and (krieger) for a
    local slope that is not > 0 (a torque that falls as the speed rises
    has no Krieger shear rate).

SourceFiles
    flowCurveAnalysis.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_flowCurveAnalysis_H
#define slurry_viscometer_flowCurveAnalysis_H

#include "couetteRelations.H"

#include <cstddef>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- How the shear rate at the bob is obtained from the speed
enum class shearRateMethod
{
    newtonian,
    krieger
};

//- The keyword of a method: "newtonian" or "krieger"
std::string shearRateMethodName(const shearRateMethod method);


//- One speed of the flow curve
struct flowCurvePoint
{
    //- Index of the row in the input
    std::size_t row;

    //- Bob speed [rpm]
    double rpm;

    //- Bob angular speed [rad/s]
    double omega;

    //- Bob torque [N m]
    double torque;

    //- Local slope d ln M/d ln Omega [-]
    double flowIndex;

    //- Shear rate at the bob [1/s]
    double shearRate;

    //- Shear stress at the bob [Pa]
    double shearStress;

    //- Apparent viscosity shearStress/shearRate [Pa s]
    double viscosity;
};


//- Local slopes d ln y/d ln x at every point; x need not be sorted,
//  points with equal x (relative 1e-9) share one slope.  x, y > 0 with at
//  least 2 distinct x.
std::vector<double> localLogSlopes
(
    const std::vector<double>& x,
    const std::vector<double>& y
);


//- The flow curve, sorted by ascending speed
std::vector<flowCurvePoint> analyseFlowCurve
(
    const couetteGeometry& geometry,
    const std::vector<double>& rpm,
    const std::vector<double>& torque,
    const shearRateMethod method
);

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
