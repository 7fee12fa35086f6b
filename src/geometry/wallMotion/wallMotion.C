/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallMotion.H"
#include "inputChecks.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::wallMotion::wallMotion()
:
    moving_(false),
    origin_(vec3::Zero()),
    axis_(vec3::UnitZ()),
    interval_(1e-4),
    angleAt_(1, 0),
    shiftAt_(1, vec3::Zero())
{}


Foam::slurry::wallMotion::wallMotion
(
    const dictionary& wallDict,
    const objectRegistry* db
)
:
    wallMotion()
{
    const dictionary* d = wallDict.findDict("motion");
    if (!d)
    {
        return;
    }
    input::checkEntries
    (
        *d,
        {"origin", "axis", "omega", "drive", "velocity", "integrationInterval"}
    );
    moving_ = true;
    interval_ = input::readPositiveOrDefault
    (
        *d, "integrationInterval", 1e-4, "quadrature interval [s]"
    );

    const vector o = input::readVector(*d, "origin", "rotation origin [m]");
    origin_ = vec3(o.x(), o.y(), o.z());
    if (d->found("axis"))
    {
        const vector a = input::readVector(*d, "axis", "rotation axis");
        if (mag(a) < SMALL)
        {
            FatalIOErrorInFunction(*d)
                << "Entry 'axis' in dictionary " << d->name()
                << " is a zero vector" << nl << exit(FatalIOError);
        }
        axis_ = vec3(a.x(), a.y(), a.z()).normalized();
    }
    if (d->found("omega") && d->found("drive"))
    {
        FatalIOErrorInFunction(*d)
            << "Dictionary " << d->name() << " gives both 'omega' and"
            << " 'drive': give one (drive: the speed is set by a controller)"
            << nl << exit(FatalIOError);
    }
    if (d->found("omega"))
    {
        omega_ = Function1<scalar>::New("omega", *d);
    }
    if (d->found("drive"))
    {
        // (the registry of the case dictionary the wall is part of)
        const IOdictionary* caseDict =
            dynamic_cast<const IOdictionary*>(&wallDict.topDict());
        if (!db && caseDict)
        {
            db = &caseDict->db();
        }
        if (!db)
        {
            FatalIOErrorInFunction(*d)
                << "Entry 'drive' in dictionary " << d->name() << ": a"
                << " drive is set while a run goes, and this dictionary is"
                << " not part of a case's" << nl << exit(FatalIOError);
        }
        drive_ = wallDrive::named(*db, d->get<word>("drive"));
    }
    if (d->found("velocity"))
    {
        velocity_ = Function1<vector>::New("velocity", *d);
    }
    if (!omega_ && !drive_ && !velocity_)
    {
        FatalIOErrorInFunction(*d)
            << "Dictionary " << d->name() << " gives none of 'omega',"
            << " 'drive' and 'velocity': a motion needs at least one" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{
    // 3-point Gauss-Legendre on [-1, 1]
    const double glX[3] = {-0.7745966692414834, 0, 0.7745966692414834};
    const double glW[3] = {5.0/9.0, 8.0/9.0, 5.0/9.0};
}


Foam::scalar Foam::slurry::wallMotion::integrateOmega
(
    const scalar t0,
    const scalar t1
) const
{
    if (drive_)
    {
        return drive_->integral(t0, t1);
    }
    if (!omega_ || t1 <= t0)
    {
        return 0;
    }
    const scalar c = 0.5*(t0 + t1), r = 0.5*(t1 - t0);
    scalar sum = 0;
    for (int k = 0; k < 3; ++k)
    {
        sum += glW[k]*omega_->value(c + r*glX[k]);
    }
    return r*sum;
}


Foam::slurry::vec3 Foam::slurry::wallMotion::integrateVelocity
(
    const scalar t0,
    const scalar t1
) const
{
    if (!velocity_ || t1 <= t0)
    {
        return vec3::Zero();
    }
    const scalar c = 0.5*(t0 + t1), r = 0.5*(t1 - t0);
    vec3 sum = vec3::Zero();
    for (int k = 0; k < 3; ++k)
    {
        const vector U = velocity_->value(c + r*glX[k]);
        sum += glW[k]*vec3(U.x(), U.y(), U.z());
    }
    return r*sum;
}


void Foam::slurry::wallMotion::integrals
(
    const scalar t,
    scalar& angle,
    vec3& shift
) const
{
    if (!drive_ && !omega_ && !velocity_)
    {
        // A fixed wall: nothing to integrate (and no cache to grow)
        angle = 0;
        shift = vec3::Zero();
        return;
    }
    const scalar tt = max(t, scalar(0));
    const std::size_t k = std::size_t(std::floor(tt/interval_));
    while (angleAt_.size() <= k)
    {
        const std::size_t j = angleAt_.size() - 1;
        const scalar a = j*interval_, b = (j + 1)*interval_;
        angleAt_.push_back(angleAt_[j] + integrateOmega(a, b));
        shiftAt_.push_back(shiftAt_[j] + integrateVelocity(a, b));
    }
    angle = angleAt_[k] + integrateOmega(k*interval_, tt);
    shift = shiftAt_[k] + integrateVelocity(k*interval_, tt);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::slurry::wallMotion::omega(const scalar t) const
{
    if (drive_)
    {
        return drive_->omega(t);
    }
    return omega_ ? omega_->value(t) : 0;
}


Foam::slurry::wallMotion::pose Foam::slurry::wallMotion::at
(
    const scalar t
) const
{
    pose p;
    p.rotation.setIdentity();
    p.shift = vec3::Zero();
    p.omega = vec3::Zero();
    p.alpha = vec3::Zero();
    p.velocity = vec3::Zero();
    p.acceleration = vec3::Zero();
    // Rates by central differences of the Function1s (forward at t = 0)
    const scalar eps = 1e-7*max(scalar(1), t);
    const scalar t0 = max(scalar(0), t - eps);
    const scalar t1 = t + eps;
    scalar angle = 0;
    vec3 shift = vec3::Zero();
    integrals(t, angle, shift);

    if (drive_)
    {
        p.rotation = Eigen::AngleAxisd(angle, axis_).toRotationMatrix();
        p.omega = drive_->omega(t)*axis_;
        p.alpha = drive_->alpha(t)*axis_;
    }
    else if (omega_)
    {
        p.rotation = Eigen::AngleAxisd(angle, axis_).toRotationMatrix();
        p.omega = omega_->value(t)*axis_;
        p.alpha = (omega_->value(t1) - omega_->value(t0))/(t1 - t0)*axis_;
    }
    if (velocity_)
    {
        const vector U = velocity_->value(t);
        p.shift = shift;
        p.velocity = vec3(U.x(), U.y(), U.z());
        const vector dU = (velocity_->value(t1) - velocity_->value(t0))/(t1 - t0);
        p.acceleration = vec3(dU.x(), dU.y(), dU.z());
    }
    p.origin = origin_ + p.shift;
    return p;
}


void Foam::slurry::wallMotion::writeInfo(Ostream& os) const
{
    if (!moving_)
    {
        os  << "fixed";
        return;
    }
    os  << "moving: origin (" << origin_[0] << ' ' << origin_[1] << ' '
        << origin_[2] << "), axis (" << axis_[0] << ' ' << axis_[1] << ' '
        << axis_[2] << ")";
    if (drive_)
    {
        os  << ", omega from a drive (set while the run goes)";
    }
    if (omega_)
    {
        os  << ", omega " << omega_->type() << " (omega(0) = "
            << omega_->value(0) << " rad/s)";
    }
    if (velocity_)
    {
        os  << ", velocity " << velocity_->type();
    }
}


// ************************************************************************* //
