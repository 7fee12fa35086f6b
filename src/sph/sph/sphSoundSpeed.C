/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The SPH liquid's speed of sound following the run's flowScale (set by
    the viscometer's schedule for each speed with 'speedOfSound perSpeed'):
    c0 from flowSoundSpeed.H with the liquid's viscosity at the flow's
    shear rate V/L (times the mean relative viscosity of a suspension),
    applied at the start of the first step after the scales change.  The
    background pressure keeps its ratio to B = rho0 c0^2/gamma, and the
    density of every particle is mapped through the two equations of
    state, rho' = rho_EOS'(p_EOS(rho) - pB + pB'), so that the gauge
    pressure field, and the forces, are continuous across the change
    (coupled: the liquid's own density, eps times it kept superficial).  The time step of that step
    already takes the larger of the two speeds.  c0 and the scales it was
    set for are in the checkpoint: a restart continues with both and maps
    nothing.

\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "flowSoundSpeed.H"
#include "particleFields.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::slurry::particleModels::sph::flowSoundSpeedOf
(
    const flowScale::value& s,
    std::string& why
) const
{
    const std::size_t n = set_.size();
    double meanRelative = 1;
    if (suspension_ && n > 0)
    {
        const double* r = set_.get(fields::relativeViscosity).begin();
        double sum = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            sum += r[i];
        }
        meanRelative = sum/n;
    }
    const double nu =
        meanRelative*rheology_->viscosity(s.velocity/s.length)
       /settings_.eos.rho0;

    // The liquid's height along gravity
    const vec3 g = gravity();
    double gH = 0;
    if (g.norm() > 0 && n > 0)
    {
        const vec3 e = g.normalized();
        const vec3* x = set_.position();
        double lo = x[0].dot(e), hi = lo;
        for (std::size_t i = 1; i < n; ++i)
        {
            lo = std::min(lo, x[i].dot(e));
            hi = std::max(hi, x[i].dot(e));
        }
        gH = g.norm()*(hi - lo);
    }

    soundSpeedBound bound;
    const scalar c0 =
        flowSoundSpeed(s.velocity, s.length, s.mach, nu, gH, bound);
    why =
        bound == soundSpeedBound::viscous
      ? "viscous bound, nu = " + std::to_string(nu) + " m^2/s"
      : bound == soundSpeedBound::hydrostatic
      ? "hydrostatic bound"
      : "inertial bound";
    return c0;
}


Foam::scalar Foam::slurry::particleModels::sph::pendingSoundSpeed() const
{
    const flowScale::value s = flowScale::of(context_.runTime);
    if (!s.isSet() || s == flowScaleApplied_)
    {
        return settings_.eos.c0;
    }
    std::string why;
    return flowSoundSpeedOf(s, why);
}


void Foam::slurry::particleModels::sph::followFlowScale()
{
    const flowScale::value s = flowScale::of(context_.runTime);
    if (!s.isSet() || s == flowScaleApplied_)
    {
        return;
    }
    std::string why;
    const scalar c0 = flowSoundSpeedOf(s, why);
    flowScaleApplied_ = s;
    if (c0 == settings_.eos.c0)
    {
        return;
    }

    // The background pressure keeps its ratio to B = rho0 c0^2/gamma (a
    // numerical device of the scale of B: a fixed one would swamp the
    // smaller B of a slower flow); the densities of the same gauge
    // pressures p - pBackground under the new equation of state
    const taitEquation old = settings_.eos;
    settings_.eos.c0 = c0;
    settings_.eos.pBackground = old.pBackground*sqr(c0/old.c0);
    const taitEquation& eos = settings_.eos;
    const std::size_t n = set_.size();
    double* rho = set_.get<double>("density").begin();
    const double* eps = fluidFraction();
    for (std::size_t i = 0; i < n; ++i)
    {
        const double e = eps ? eps[i] : 1.0;
        const double gauge = old.pressure(rho[i]/e) - old.pBackground;
        rho[i] = e*eos.density(gauge + eos.pBackground);
    }

    Info<< "sph (" << set_.name().c_str() << "): speed of sound " << c0
        << " m/s, background pressure " << eos.pBackground << " Pa at t = "
        << time_ << " (was " << old.c0 << "; Mach "
        << s.mach << " of " << s.velocity << " m/s across " << s.length
        << " m, " << why.c_str() << ")" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::scaleMotion(const scalar f)
{
    particleModel::scaleMotion(f);
    if (settings_.integration.implicit)
    {
        const std::size_t n = set_.size();
        vec3* aV = set_.get<vec3>("viscousAcceleration").begin();
        for (std::size_t i = 0; i < n; ++i)
        {
            aV[i] *= f;
        }
    }
}


// ************************************************************************* //
