/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "restitutionCalibration.H"
#include "hertzMindlin.H"

#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

double Foam::slurry::granular::clippedRestitution(const double beta)
{
    // x'' = -(x^1.5 + c x^0.25 x'), the force clipped at zero; the elastic
    // contact lasts about 3.2 in these units
    const double c = dampingPrefactor*std::sqrt(1.5)*std::fabs(beta);
    using state = std::array<double, 2>;
    const auto force = [c](const state& s)
    {
        const double x = std::max(s[0], 0.0);
        return std::max(std::pow(x, 1.5) + c*std::pow(x, 0.25)*s[1], 0.0);
    };
    const auto rhs = [&](const state& s, state& dsdt, double)
    {
        dsdt[0] = s[1];
        dsdt[1] = -force(s);
    };

    boost::numeric::odeint::runge_kutta4<state> stepper;
    const double dt = 1e-4;
    state s{0.0, 1.0};
    double t = 0;
    bool loaded = false;
    for (std::int64_t step = 0; step < 100000000; ++step)
    {
        const state before = s;
        const double fBefore = force(before);
        stepper.do_step(rhs, s, t, dt);
        t += dt;
        const double fAfter = force(s);
        loaded = loaded || fAfter > 0;

        // The contact ends where the force vanishes (the bodies then
        // separate at constant speed) or the overlap does
        if (loaded && (fAfter <= 0 || s[0] <= 0))
        {
            // Linear interpolation of the velocity to the end
            const double w =
                (fBefore > 0) ? fBefore/(fBefore - (fAfter > 0 ? fAfter : 0)) : 1;
            const double vEnd = before[1] + w*(s[1] - before[1]);
            return std::max(-vEnd, 0.0);
        }
    }
    throw std::runtime_error("clippedRestitution: contact did not end");
}


double Foam::slurry::granular::clippedDampingBeta(const double e)
{
    if (!(e > 0) || e > 1)
    {
        throw std::domain_error("clippedDampingBeta: e must be in (0, 1]");
    }
    if (e == 1)
    {
        return 0;
    }

    // clippedRestitution falls from 1 (beta = 0) towards 0 as beta grows
    double hi = 1;
    while (clippedRestitution(hi) > e && hi < 1e6)
    {
        hi *= 2;
    }
    const auto f = [e](const double b) { return clippedRestitution(b) - e; };
    boost::uintmax_t maxIter = 100;
    const auto root = boost::math::tools::toms748_solve
    (
        f, 0.0, hi, 1 - e, f(hi),
        boost::math::tools::eps_tolerance<double>(40), maxIter
    );
    return -0.5*(root.first + root.second);
}

// ************************************************************************* //
