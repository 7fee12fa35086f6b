/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sectorPeriodicity.H"
#include "inputChecks.H"
#include "mathematicalConstants.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sectorPeriodicity::sectorPeriodicity
(
    const vec3& origin,
    int axis,
    scalar angleDeg
)
:
    origin_(origin),
    axis_(axis),
    e1_((axis + 1) % 3),
    e2_((axis + 2) % 3),
    angle_(angleDeg*constant::mathematical::pi/180),
    sectors_(label(std::round(360/angleDeg)))
{
    if (axis < 0 || axis > 2)
    {
        FatalErrorInFunction
            << "axis " << axis << " is not a coordinate axis" << nl
            << exit(FatalError);
    }
    if (sectors_ < 2 || std::abs(sectors_*angleDeg - 360) > 1e-9*360)
    {
        FatalErrorInFunction
            << "sector angle " << angleDeg << " deg: 360/angle must be a"
            << " whole number of at least 2" << nl << exit(FatalError);
    }
    // (the exact angle of a whole number of sectors)
    angle_ = constant::mathematical::twoPi/sectors_;

    turns_.resize(2*sectors_ - 1);
    for (label k = -(sectors_ - 1); k <= sectors_ - 1; ++k)
    {
        const scalar a = k*angle_;
        mat3 R = mat3::Identity();
        R(e1_, e1_) = std::cos(a);
        R(e1_, e2_) = -std::sin(a);
        R(e2_, e1_) = std::sin(a);
        R(e2_, e2_) = std::cos(a);
        turns_[k + sectors_ - 1] = R;
    }
}


Foam::slurry::sectorPeriodicity::sectorPeriodicity(const dictionary& dict)
:
    sectorPeriodicity
    (
        [&dict]()
        {
            input::checkEntries(dict, {"axis", "origin", "angle"});
            const vector o =
                dict.found("origin")
              ? input::readVector(dict, "origin", "point on the axis [m]")
              : vector::zero;
            return vec3(o.x(), o.y(), o.z());
        }(),
        [&dict]()
        {
            const vector a = input::readVector(dict, "axis", "axis");
            int ax = -1;
            for (int k = 0; k < 3; ++k)
            {
                if (mag(a) > 0 && std::abs(std::abs(a[k]) - mag(a)) < 1e-12*mag(a))
                {
                    ax = k;
                }
            }
            if (ax < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'axis' in dictionary " << dict.name()
                    << " must be a coordinate axis, e.g. (0 0 1)" << nl
                    << exit(FatalIOError);
            }
            return ax;
        }(),
        [&dict]()
        {
            const scalar a = input::readInRange
            (
                dict, "angle", SMALL, 180, "sector angle [deg]"
            );
            const scalar s = 360/a;
            if (std::abs(s - std::round(s)) > 1e-9*s)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'angle' " << a << " in dictionary "
                    << dict.name() << ": 360/angle = " << s
                    << " must be a whole number (e.g. 10, 15, 30, 45)"
                    << nl << exit(FatalIOError);
            }
            return a;
        }()
    )
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::slurry::sectorPeriodicity::theta(const vec3& x) const
{
    scalar t = std::atan2(x[e2_] - origin_[e2_], x[e1_] - origin_[e1_]);
    if (t < 0)
    {
        t += constant::mathematical::twoPi;
    }
    return t;
}


Foam::scalar
Foam::slurry::sectorPeriodicity::distanceToSector(const vec3& x) const
{
    const scalar d1 = x[e1_] - origin_[e1_];
    const scalar d2 = x[e2_] - origin_[e2_];
    if (theta(x) < angle_)
    {
        return 0;
    }
    // Nearest point of the two bounding rays (the sector is convex)
    scalar best = std::hypot(d1, d2);
    for (const scalar a : {scalar(0), angle_})
    {
        const scalar u1 = std::cos(a), u2 = std::sin(a);
        const scalar t = d1*u1 + d2*u2;
        if (t > 0)
        {
            best = std::min(best, std::abs(d2*u1 - d1*u2));
        }
    }
    return best;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int Foam::slurry::sectorPeriodicity::wrap(vec3& x) const
{
    int total = 0;
    // (twice at most: a point turned onto the seam by round-off)
    for (int pass = 0; pass < 2; ++pass)
    {
        const label k = label(std::floor(theta(x)/angle_));
        if (k <= 0)
        {
            break;
        }
        const int turnBy = (k >= sectors_) ? -(sectors_ - 1) : -int(k);
        x = origin_ + turn(turnBy)*(x - origin_);
        total += turnBy;
    }
    // Net turn as the smallest equivalent
    total %= int(sectors_);
    return total;
}


void Foam::slurry::sectorPeriodicity::images
(
    const vec3* x,
    std::size_t n,
    scalar cutoff,
    std::vector<std::uint32_t>& source,
    std::vector<int>& turn
) const
{
    const scalar s = std::sin(angle_), c = std::cos(angle_);
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar d1 = x[i][e1_] - origin_[e1_];
        const scalar d2 = x[i][e2_] - origin_[e2_];
        // Distances from the two seam planes (positive inside)
        const scalar toSeam0 = d2;
        const scalar toSeam1 = d1*s - d2*c;
        if (toSeam0 >= cutoff && toSeam1 >= cutoff)
        {
            continue;
        }
        for (label k = 1; k < sectors_; ++k)
        {
            const vec3 y = origin_ + turns_[k + sectors_ - 1]*(x[i] - origin_);
            if (distanceToSector(y) < cutoff)
            {
                source.push_back(std::uint32_t(i));
                // (the smaller of the two equivalent turns, k or k - sectors)
                turn.push_back(2*k <= sectors_ ? int(k) : int(k - sectors_));
            }
        }
    }
}


void Foam::slurry::sectorPeriodicity::wholeRingLoad
(
    vec3& force,
    vec3& torque
) const
{
    const scalar fa = force[axis_], ta = torque[axis_];
    force = vec3::Zero();
    torque = vec3::Zero();
    force[axis_] = sectors_*fa;
    torque[axis_] = sectors_*ta;
}


void Foam::slurry::sectorPeriodicity::writeInfo(Ostream& os) const
{
    os  << "rotational periodicity: sector of "
        << angle_*180/constant::mathematical::pi << " deg ("
        << sectors_ << " round axis " << "xyz"[axis_] << " through ("
        << origin_[0] << ' ' << origin_[1] << ' ' << origin_[2] << "))";
}


// ************************************************************************* //
