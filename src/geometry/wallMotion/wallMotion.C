/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallMotion.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::wallMotion::wallMotion()
:
    moving_(false),
    origin_(vec3::Zero()),
    axis_(vec3::UnitZ())
{}


Foam::slurry::wallMotion::wallMotion(const dictionary& wallDict)
:
    wallMotion()
{
    const dictionary* d = wallDict.findDict("motion");
    if (!d)
    {
        return;
    }
    input::checkEntries(*d, {"origin", "axis", "omega", "velocity"});
    moving_ = true;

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
    if (d->found("omega"))
    {
        omega_ = Function1<scalar>::New("omega", *d);
    }
    if (d->found("velocity"))
    {
        velocity_ = Function1<vector>::New("velocity", *d);
    }
    if (!omega_ && !velocity_)
    {
        FatalIOErrorInFunction(*d)
            << "Dictionary " << d->name() << " gives neither 'omega' nor"
            << " 'velocity': a motion needs at least one" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::slurry::wallMotion::omega(const scalar t) const
{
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
    if (omega_)
    {
        const scalar angle = omega_->integrate(0, t);
        p.rotation = Eigen::AngleAxisd(angle, axis_).toRotationMatrix();
        p.omega = omega_->value(t)*axis_;
        p.alpha = (omega_->value(t1) - omega_->value(t0))/(t1 - t0)*axis_;
    }
    if (velocity_)
    {
        const vector s = velocity_->integrate(0, t);
        const vector U = velocity_->value(t);
        p.shift = vec3(s.x(), s.y(), s.z());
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
