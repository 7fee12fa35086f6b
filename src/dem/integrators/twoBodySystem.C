/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "twoBodySystem.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::twoBodySystem::computeForces(const double dt)
{
    a_.force = a_.mass*gravity_;
    a_.torque.setZero();
    if (!withWall_)
    {
        b_.force = b_.mass*gravity_;
        b_.torque.setZero();
    }

    kinematics_ =
        withWall_
      ? spherePlaneKinematics(a_, wall_)
      : sphereSphereKinematics(a_, b_);

    contact_ = pairForce
    (
        law_, coeffs_, Rstar_, mstar_, kinematics_, dt, history_
    );

    a_.force += contact_.force;
    a_.torque += contact_.torqueI;
    if (!withWall_)
    {
        b_.force -= contact_.force;
        b_.torque += contact_.torqueJ;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::twoBodySystem::twoBodySystem
(
    const contactLaw& law,
    const pairCoeffs& coeffs,
    const rigidSphere& a,
    const rigidSphere& b,
    const vec3& gravity
)
:
    law_(law),
    coeffs_(coeffs),
    a_(a),
    b_(b),
    wall_(),
    withWall_(false),
    gravity_(gravity),
    Rstar_(granular::effectiveRadius(a.radius, b.radius)),
    mstar_(granular::effectiveMass(a.mass, b.mass)),
    time_(0)
{
    computeForces(0);
}


Foam::slurry::granular::twoBodySystem::twoBodySystem
(
    const contactLaw& law,
    const pairCoeffs& coeffs,
    const rigidSphere& a,
    const planeWall& wall,
    const vec3& gravity
)
:
    law_(law),
    coeffs_(coeffs),
    a_(a),
    b_(),
    wall_(wall),
    withWall_(true),
    gravity_(gravity),
    Rstar_(a.radius),
    mstar_(a.mass),
    time_(0)
{
    wall_.normal.normalize();
    computeForces(0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::granular::twoBodySystem::step(const double dt)
{
    const double h = 0.5*dt;

    kick(a_, h);
    drift(a_, dt);
    if (withWall_)
    {
        wall_.point += dt*wall_.velocity;
    }
    else
    {
        kick(b_, h);
        drift(b_, dt);
    }

    computeForces(dt);

    kick(a_, h);
    if (!withWall_)
    {
        kick(b_, h);
    }

    time_ += dt;
}


Foam::slurry::granular::impactSummary
Foam::slurry::granular::twoBodySystem::runImpact
(
    const double dt,
    const double maxTime
)
{
    impactSummary r;
    bool started = inContact();
    if (started)
    {
        r.startTime = time_;
    }

    const double tEnd = time_ + maxTime;
    double prevOverlap = kinematics_.overlap;
    double prevTime = time_;

    while (time_ < tEnd)
    {
        step(dt);
        const double overlap = kinematics_.overlap;

        if (!started && overlap > 0)
        {
            started = true;
            r.startTime =
                prevTime + dt*(-prevOverlap)/(overlap - prevOverlap);
        }

        if (started)
        {
            r.maxOverlap = std::max(r.maxOverlap, overlap);
            const double FnAbs = std::fabs(contact_.normalForce);
            r.maxNormalForce = std::max(r.maxNormalForce, FnAbs);
            const double FtMax = coeffs_.friction*FnAbs;
            if (FtMax > 0)
            {
                r.maxFrictionRatio = std::max
                (
                    r.maxFrictionRatio,
                    contact_.tangentialForce.norm()/FtMax
                );
            }

            if (overlap <= 0)
            {
                r.endTime =
                    prevTime + dt*prevOverlap/(prevOverlap - overlap);
                r.completed = true;
                break;
            }
        }

        prevOverlap = overlap;
        prevTime = time_;
    }

    return r;
}


// ************************************************************************* //
