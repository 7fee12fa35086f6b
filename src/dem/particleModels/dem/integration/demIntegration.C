/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The integration of the DEM model: velocity Verlet (kick-drift-kick)
    of translation and rotation with gravity and the fluid forces of a
    coupling, one DEM step after another, with the forces of the pair and
    particle sweeps (demSweeps.C) between the half kicks.

    Coupled two-way, the drag on a sphere is that of its slip with the
    liquid round it, and that liquid takes up the momentum the sphere
    gains: the solids' impulse goes back to the liquid at the end of the
    solver step, and within the step the drag sees the liquid's velocity
    of the step's start less that share (semi-implicit exchange),
    \f[
        \mathbf{f} = \beta\,\big(\mathbf{u}_f
            - M (\mathbf{v} - \mathbf{v}^0) - \mathbf{v}\big),
        \qquad M = \frac{(1 - \varepsilon)\rho_s}{\varepsilon\rho_f}
    \f]
    with M the local mass ratio of solids to liquid (the fluid fraction
    and the liquid's density at the sphere, from the coupling) and
    \f$ \mathbf{v}^0 \f$ the sphere's velocity at the step's start.  The
    slip then relaxes at the two-body rate \f$ \beta (1 + M)/m \f$ for
    any step (the sub-steps resolve half of \f$ m/(\beta (1 + M)) \f$).
    Held explicitly (M = 0) the slip would change by
    \f$ e^{-a}(1 + M) - M \f$ per step (a = dt beta/m), unstable for
    \f$ a > \ln((M + 1)/(M - 1)) \f$ when M > 1: dense, heavy solids
    (above about 60 wt% of quartz in water), where an 80 wt% slurry in a
    viscous liquid blew up in 50 steps.

    Integration: velocity Verlet (kick-drift-kick) of translation and
    rotation with gravity (rigidBodies.H), the implicit step of the
    lubrication films (demLubrication.C) between the first half kick and
    the drift; the damping and history
    increments use the half-step velocities, as in LAMMPS' nve/sphere.
    Solid spheres: \f$ m = \tfrac43\pi R^3\rho \f$,
    \f$ I = \tfrac25 m R^2 \f$.  A solver step is split into subSteps DEM
    steps (or, with 'auto', into as many as the time-step limit needs).

\*---------------------------------------------------------------------------*/

#include "dem.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::resetForces()
{
    const std::size_t n = set_.size();
    const vec3 g = context_.gravity;
    const fluidLoad fl = fluidLoads();
    sums_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        sums_[i].F = mass_[i]*g;
        sums_[i].T.setZero();
        if (fl.beta)
        {
            // (the fluid force of the last step, which the next kick uses)
            sums_[i].F += fl.last[i];
        }
        else if (fl.held)
        {
            sums_[i].F += fl.held[i];
        }
    }
}

Foam::slurry::particleModels::dem::fluidLoad
Foam::slurry::particleModels::dem::fluidLoads()
{
    fluidLoad fl;
    if (coupled())
    {
        fl.held = set_.get(fields::fluidForce).begin();
        fl.beta = set_.get(fields::dragCoefficient).begin();
        fl.fluidVelocity = set_.get(fields::fluidVelocity).begin();
        fl.meanDrag = set_.get(fields::dragForce).begin();
        fl.last = set_.get(fields::fluidForceLast).begin();
        if (loading_.size() == set_.size() && !loading_.empty())
        {
            fl.loading = loading_.data();
            fl.startVelocity = startVelocity_.data();
        }
    }
    return fl;
}

void Foam::slurry::particleModels::dem::beginCoupledStep()
{
    // The local mass ratio of solids to liquid and the velocities of the
    // step's start, for the semi-implicit exchange
    const std::size_t np = set_.size();
    loading_.clear();
    startVelocity_.clear();
    if (twoWay())
    {
        const double* rhoF = set_.get(fields::fluidDensity).begin();
        const double* eps = set_.get(fields::fluidFraction).begin();
        const double* R = set_.get<double>("radius").begin();
        loading_.resize(np);
        for (std::size_t i = 0; i < np; ++i)
        {
            const double rhoS = mass_[i]/(4.0/3.0*granular::demPi*R[i]*R[i]*R[i]);
            loading_[i] =
                (rhoF[i] > 0 && eps[i] > 0 && eps[i] < 1)
              ? (1 - eps[i])*rhoS/(eps[i]*rhoF[i])
              : 0;
        }
        startVelocity_.assign(set_.velocity(), set_.velocity() + np);
    }
}


void Foam::slurry::particleModels::dem::computeForces
(
    const scalar dt,
    const bool kick
)
{
    pairSweep(dt);
    particleSweep(dt, kick);
    wallContacts_.assign(wallBuffers_, set_.id(), set_.size());
    sumWallLoads(dt);
}


// Each DEM force acts half a step in the kick at the end of its step and
// half in the kick at the start of the next, so the impulse of the solver
// step is the sum of the half-step kicks of the previous and the new force;
// its mean ('dragForce') is what the fluid gets back, exactly (the liquid
// round the particle gives up what it gains)
bool Foam::slurry::particleModels::dem::kickAndDrift
(
    const scalar h,
    double& maxDisplacement2
)
{
    const std::size_t n = set_.size();
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    vec3* w = set_.get<vec3>("angularVelocity").begin();
    const vec3* F = set_.get<vec3>("force").begin();
    const vec3* T = set_.get<vec3>("torque").begin();
    const domainBox& box = context_.domain;
    const granular::periodicImage& image = image_;
    const bool periodic = periodic_;
    const double hh = 0.5*h;
    const vec3 g = context_.gravity;
    const double* m = mass_.data();
    const double* im = invMass_.data();
    const double* iI = invInertia_.data();
    const vec3* xb = xBuild_.data();
    sums_.resize(n);
    bodyLoad* sum = sums_.data();

    // Fluid forces of a coupling, held over the step (absent: none);
    // rotational periodicity: the particles that drift through a seam
    const fluidLoad fl = fluidLoads();
    const sectorPeriodicity* sector = sector_.get();
    std::vector<vec3*> turning;
    if (sector)
    {
        wrapped_.assign(n, 0);
        turning = turningFields();
    }
    int* wrapped = wrapped_.data();
    bool anyWrapped = false;

    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        v[i] += (hh*im[i])*F[i];
        w[i] += (hh*iI[i])*T[i];
    }

    // The lubrication films act on the velocities the particles drift
    // with (implicitly: the step of the films' relaxation is stable)
    lubricate(h);

    // The force sums start again from gravity and the fluid forces
    double maxDisp2 = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxDisp2) reduction(||:anyWrapped) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        sum[i].F = m[i]*g;
        sum[i].T.setZero();
        if (fl.beta)
        {
            // (the mean of the half-step kicks: the step's impulse)
            const vec3 f = fl.force(i, v[i]);
            sum[i].F += f;
            fl.meanDrag[i] += dragWeight_*(fl.last[i] + f);
            fl.last[i] = f;
        }
        else if (fl.held)
        {
            sum[i].F += fl.held[i];
        }
        x[i] += h*v[i];
        if (sector)
        {
            const int k = sector->wrap(x[i]);
            if (k != 0)
            {
                wrapped[i] = k;
                turnParticle(i, k, turning);
                anyWrapped = true;
            }
        }
        vec3 d = x[i] - xb[i];
        if (periodic)
        {
            if (image.wrap(x[i]))
            {
                box.wrap(x[i]);
            }
            d = x[i] - xb[i];
            image.fold(d);
        }
        maxDisp2 = std::max(maxDisp2, d.squaredNorm());
    }
    maxDisplacement2 = maxDisp2;
    return anyWrapped;
}


void Foam::slurry::particleModels::dem::step(const scalar t1, const scalar h)
{
    // At fixed step indices (the state of a restart holds the count): the
    // positions and forces are those of the last evaluation, the force
    // sums of this step are not begun yet
    if
    (
        reorderSelf_
     && nDemSteps_ % std::uint64_t(settings_.reorderInterval) == 0
    )
    {
        reorder();
    }

    // First half kick and drift
    double maxDisp2 = 0;
    const bool anyWrapped = kickAndDrift(h, maxDisp2);

    time_ = t1;
    placeWalls(t1);

    // Rebuild when a pair may have closed the skin, or a wall and a
    // particle together
    // (the largest displacement since the build never shrinks: a pair the
    // sweep has begun to evaluate stays evaluated until the next build)
    const double dMax = std::sqrt(maxDisp2);
    maxDisplacement_ = max(maxDisplacement_, dMax);
    bool rebuildNow = 2*dMax > contactSkin();
    if (anyWrapped)
    {
        // (the images and the pairs across the seams change)
        turnHistories();
        rebuildNow = true;
    }
    if (wallsNeedRebuild(dMax) || rebuildNow)
    {
        rebuild(false);
    }

    computeForces(h, true);
    ++nDemSteps_;
}


// ************************************************************************* //
