/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    The damping that gives an input restitution when the attractive normal
    force is clipped at zero.

    With the viscoelastic Hertz damping of contactLaw.H,
    \f$ F_n = \tfrac43 Y^*\sqrt{R^*}\delta^{3/2}
      - 2\sqrt{5/6}\,\beta\sqrt{2 Y^*\sqrt{R^*\delta}\,m^*}\,\dot\delta \f$,
    scaling the overlap and the time by the impact leaves one equation,
    \f[
        x'' = -x^{3/2} - c\,x^{1/4} x', \qquad x(0) = 0,\ x'(0) = 1,
        \qquad c = 2\sqrt{5/6}\,\sqrt{3/2}\,|\beta| = \sqrt5\,|\beta|,
    \f]
    so the restitution depends on beta alone, not on the impact speed,
    the sizes or the stiffness.  Kept whole, the force returns
    \f$ e \f$ for \f$ \beta = \ln e/\sqrt{\ln^2 e + \pi^2} \f$
    (dampingBeta); clipped at zero it returns more (0.397 for that beta
    of e = 0.3).  clippedRestitution integrates the clipped equation
    (Boost.Odeint's fourth-order Runge-Kutta; the contact ends where the
    force vanishes, found by interpolation within the step) and
    clippedDampingBeta inverts it (Boost.Math's TOMS 748), so that the
    measured restitution is the input one.

SourceFiles
    restitutionCalibration.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_restitutionCalibration_H
#define slurry_restitutionCalibration_H

namespace Foam
{
namespace slurry
{
namespace granular
{

//- Restitution of a Hertz contact with the viscoelastic damping of
//  coefficient beta when the attractive normal force is clipped
double clippedRestitution(const double beta);

//- The beta (negative, as dampingBeta's) for which clippedRestitution
//  is e, for e in (0, 1]; within 1e-6 of e (the integration step)
double clippedDampingBeta(const double e);

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
