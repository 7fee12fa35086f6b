/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The time step of the DEM model: the Rayleigh step of the smallest
    particle of each material and the Hertz contact time of the stiffest
    pair at the impact speed give the limit of the DEM step (dem.H); the
    number of DEM steps per solver step (given, or with 'auto' from the
    limit and the drag relaxation time of a coupled set).

    Time-step limit (printed at the start, with a warning when the DEM
    step exceeds it):
    \f[
        \Delta t_{DEM} \le \min\left(f_R\,\Delta t_R,\;
            t_c(v_{imp})/n_c\right)
    \f]
    with the Rayleigh step \f$ \Delta t_R \f$ of the smallest particle of
    each material, the Hertz contact time \f$ t_c \f$ of the stiffest
    pair (particle-particle and particle-wall) at the impact speed
    \f$ v_{imp} \f$, \f$ f_R \f$ = rayleighFraction (EDEM guidance: 0.2 to
    0.4) and \f$ n_c \f$ = stepsPerContact.  The default impact speed is
    the largest of the particles' speed at the start, the free-fall speed
    over the domain's height along gravity and the walls' speed.

\*---------------------------------------------------------------------------*/

#include "dem.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

double Foam::slurry::particleModels::dem::defaultImpactVelocity
(
    const double vMax
) const
{
    // Free fall over the domain's height along gravity, the particles'
    // and the walls' speeds
    const vec3& g = context_.gravity;
    const double gMag = g.norm();
    double H = 0;
    if (gMag > 0)
    {
        H = context_.domain.length().cwiseProduct(g/gMag).cwiseAbs().sum();
    }
    double speed = max(vMax, std::sqrt(2*gMag*H));
    const scalar t0 = context_.runTime.value();
    for (label wi = 0; wi < label(walls_.size()); ++wi)
    {
        if (walls_[wi]->moving())
        {
            const wallMotion::pose p = walls_[wi]->motion().at(t0);
            speed = max
            (
                speed,
                p.velocity.norm() + p.omega.norm()*lever_[wi]
            );
        }
    }
    return speed;
}


void Foam::slurry::particleModels::dem::contactLimits
(
    const std::vector<double>& Rm
)
{
    const label nMat = table_.size();
    rayleighStep_ = VGREAT;
    contactTime_ = VGREAT;
    for (label a = 0; a < nMat; ++a)
    {
        if (Rm[a] == VGREAT)
        {
            continue;
        }
        if (std::isfinite(table_.material(a).youngsModulus))
        {
            const scalar dtR = table_.rayleighTimeStep(a, Rm[a]);
            if (dtR < rayleighStep_)
            {
                rayleighStep_ = dtR;
                rayleighMaterial_ = table_.names()[a];
            }
        }
        if (!(impactVelocity_ > 0))
        {
            continue;
        }
        const double ma =
            4.0/3.0*granular::demPi*std::pow(Rm[a], 3)
           *table_.material(a).density;

        // Against every particle material present and every wall
        auto consider = [&](const label b, double Rb, double mb)
        {
            const scalar tc = table_.contactTime
            (
                a, Rm[a], ma, b, Rb, mb, impactVelocity_
            );
            if (tc < contactTime_)
            {
                contactTime_ = tc;
                contactPair_ =
                    "(" + table_.names()[a] + " "
                  + table_.names()[b] + ")";
            }
        };
        for (label b = 0; b < nMat; ++b)
        {
            if (Rm[b] < VGREAT)
            {
                consider
                (
                    b, Rm[b],
                    4.0/3.0*granular::demPi*std::pow(Rm[b], 3)
                   *table_.material(b).density
                );
            }
        }
        for (const auto& W : walls_)
        {
            consider(W->material(), granular::rigid, granular::rigid);
        }
    }
}


void Foam::slurry::particleModels::dem::estimateTimeStep()
{
    const std::size_t n = set_.size();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    const vec3* v = set_.velocity();

    // Smallest radius of each particle material present
    std::vector<double> Rm(table_.size(), VGREAT);
    double vMax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Rm[mat[i]] = min(Rm[mat[i]], R[i]);
        vMax = max(vMax, v[i].norm());
    }

    impactVelocity_ =
        settings_.impactVelocity > 0
      ? settings_.impactVelocity
      : defaultImpactVelocity(vMax);

    contactLimits(Rm);

    if (!stepLimitRestored_)
    {
        stepLimit_ = min
        (
            settings_.rayleighFraction*rayleighStep_,
            contactTime_/settings_.stepsPerContact
        );
        if (!(stepLimit_ < VGREAT))
        {
            stepLimit_ = VGREAT;
        }
    }
}


Foam::label Foam::slurry::particleModels::dem::subStepsFor(const scalar dt)
{
    label n = settings_.subSteps;
    if (n <= 0)
    {
        // The contact limit, and half the drag relaxation time
        // m/(beta (1 + M)) of the fastest-relaxing particle (explicit drag
        // is stable below 2)
        const std::size_t np = set_.size();
        double limit = stepLimit_;
        const fluidLoad fl = fluidLoads();
        if (fl.beta)
        {
            for (std::size_t i = 0; i < np; ++i)
            {
                if (fl.beta[i] > 0)
                {
                    const double M = fl.loading ? fl.loading[i] : 0;
                    limit = std::min
                    (
                        limit, 0.5*mass_[i]/(fl.beta[i]*(1 + M))
                    );
                }
            }
        }
        n = max(label(1), label(std::ceil(dt/limit - 1e-9)));
    }
    return n;
}


void Foam::slurry::particleModels::dem::checkStepLimit() const
{
    const scalar dt = context_.runTime.deltaTValue();
    const label subSteps = settings_.subSteps;
    if (subSteps > 0 && dt/subSteps > stepLimit_)
    {
        WarningInFunction
            << "DEM step of set '" << set_.name().c_str() << "' deltaT/"
            << "subSteps = " << dt/subSteps << " s exceeds the estimated"
            << " limit " << stepLimit_ << " s ("
            << settings_.rayleighFraction
            << " of the Rayleigh step " << rayleighStep_ << " s, or the"
            << " Hertz contact time " << contactTime_ << " s at "
            << impactVelocity_ << " m/s over " << settings_.stepsPerContact
            << " steps): the run may go unstable or inaccurate."
            << " Raise subSteps (or use 'subSteps auto;') or reduce deltaT"
            << nl << endl;
    }
}


// ************************************************************************* //
