/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cylinderWall.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "Vector2D.H"

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(cylinderWall, 0);
    addToRunTimeSelectionTable(wall, cylinderWall, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::cylinderWall::cylinderWall
(
    const word& name,
    const dictionary& dict,
    const domainBox& domain
)
:
    wall(name, dict, domain),
    closed_(false),
    a0_(-GREAT),
    a1_(GREAT)
{
    input::checkEntries
    (
        dict,
        {"type", "centre", "axis", "radius", "fluidSide", "extent", "motion"}
    );
    const vector c = input::readVector(dict, "centre", "point on the axis [m]");
    const vector a = input::readVector(dict, "axis", "cylinder axis");
    centre_ = vec3(c.x(), c.y(), c.z());
    axis_ = vec3(a.x(), a.y(), a.z());
    if (axis_.norm() < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'axis' in dictionary " << dict.name()
            << " is a zero vector" << nl << exit(FatalIOError);
    }
    axis_.normalize();
    radius_ = input::readPositive(dict, "radius", "cylinder radius [m]");
    fluidInside_ =
        input::readChoice(dict, "fluidSide", {"inside", "outside"})
     == "inside";

    const int ax = coordinateAxis(axis_);
    if ((domain.dimension() == 2 && ax != 2) || ax < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'axis' in dictionary " << dict.name() << ": the axis"
            << " must be z in 2D and a coordinate axis in 3D" << nl
            << exit(FatalIOError);
    }

    if (dict.found("extent"))
    {
        const Vector2D<scalar> e = dict.get<Vector2D<scalar>>("extent");
        if (domain.dimension() != 3 || !(e.x() < e.y()))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'extent' in dictionary " << dict.name() << " is ("
                << e.x() << ' ' << e.y() << "): expected the axial"
                << " coordinates (a0 a1), a0 < a1, of the closed ends [m]"
                << " (3D only)" << nl << exit(FatalIOError);
        }
        closed_ = true;
        a0_ = e.x();
        a1_ = e.y();
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::slurry::cylinderWall::closedDistance
(
    const vec3& x
) const
{
    const scalar dr = radial(x) - radius_;
    const scalar s = (x - centre_).dot(axis_);
    const scalar da = std::max(a0_ - s, s - a1_);
    const scalar outside = std::hypot(std::max(dr, 0.0), std::max(da, 0.0));
    return outside + std::min(std::max(dr, da), 0.0);
}


void Foam::slurry::cylinderWall::closedDummies
(
    const scalar dx,
    const scalar depth,
    const dummyLayout& layout,
    std::vector<vec3>& x0,
    std::vector<scalar>& volume
) const
{
    const int ax = coordinateAxis(axis_);
    const int e1 = (ax + 1) % 3, e2 = (ax + 2) % 3;
    const scalar dn = layout.spacing;
    const scalar tol = 1e-9*dx;

    // Axial layers dx apart, dx/2 off the lower end face (or the domain's
    // lower face when that end lies beyond it), over the domain
    const scalar c = centre_[ax];
    const scalar lo = domain_.min()[ax] - c, hi = domain_.max()[ax] - c;
    const scalar anchor = (a0_ > lo) ? a0_ : lo;
    std::vector<scalar> zs;
    for
    (
        label k = label(std::floor((lo - anchor)/dx - 0.5));
        anchor + (k + 0.5)*dx < hi;
        ++k
    )
    {
        const scalar z = anchor + (k + 0.5)*dx;
        if (z > lo)
        {
            zs.push_back(z);
        }
    }

    // Rings firstDepth + l spacing behind the side (l >= 0), continued
    // towards the axis (fluid inside: l < 0 under a closed end; fluid
    // outside: the rings of the bob's body)
    const scalar sgn = fluidInside_ ? 1 : -1;
    const label lMin =
        fluidInside_
      ? -label(std::floor((radius_ + layout.firstDepth - 0.25*dx)/dn))
      : 0;
    const label lMax =
        fluidInside_
      ? label(std::floor((depth - layout.firstDepth)/dn + 1e-9))
      : label(std::floor((radius_ - layout.firstDepth - 0.25*dx)/dn));
    const label m = std::max(label(1), layout.sectors);

    for (label l = lMin; l <= lMax; ++l)
    {
        const scalar r = radius_ + sgn*(layout.firstDepth + l*dn);
        if (r <= 0.25*dx)
        {
            continue;
        }
        const label nSector = std::max
        (
            label(m > 1 ? 1 : 3),
            label(std::round(constant::mathematical::twoPi*r/(dx*m)))
        );
        const scalar dTheta = constant::mathematical::twoPi/(m*nSector);
        const scalar stagger = 0.5*(((l % 2) + 2) % 2);
        for (const scalar z : zs)
        {
            for (label k = 0; k < nSector; ++k)
            {
                const scalar theta = (k + stagger)*dTheta;
                vec3 x = centre_;
                x[e1] += r*std::cos(theta);
                x[e2] += r*std::sin(theta);
                x[ax] = c + z;
                // In the solid, within depth of the surface
                const scalar d = signedDistance0(x);
                if (d < 0 && d >= -depth - tol)
                {
                    x0.push_back(x);
                    volume.push_back(r*dTheta*dn*dx);
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::cylinderWall::dummyParticles
(
    const scalar dx,
    const scalar depth,
    const dummyLayout& layout,
    std::vector<vec3>& x0,
    std::vector<scalar>& volume
) const
{
    if (closed_)
    {
        closedDummies(dx, depth, layout, x0, volume);
        return;
    }
    const int ax = coordinateAxis(axis_);
    const int e1 = (ax + 1) % 3, e2 = (ax + 2) % 3;

    // Positions along the axis: one (2D) or a lattice over the box (3D)
    std::vector<scalar> zs;
    if (domain_.dimension() == 2)
    {
        zs.push_back(0);
    }
    else
    {
        const label nz = label(std::floor(domain_.length()[ax]/dx + 0.5));
        for (label k = 0; k < nz; ++k)
        {
            zs.push_back(domain_.min()[ax] + (k + 0.5)*dx);
        }
    }
    const scalar axialDepth = (domain_.dimension() == 2) ? 1 : dx;
    const scalar dn = layout.spacing;
    const label nLayers =
        label(std::floor((depth - layout.firstDepth)/dn + 1e-9)) + 1;

    for (label layer = 0; layer < nLayers; ++layer)
    {
        const scalar r =
            fluidInside_
          ? radius_ + layout.firstDepth + layer*dn
          : radius_ - layout.firstDepth - layer*dn;
        if (r <= 0.25*dx)
        {
            break;
        }
        // (with sectors: the rings of one sector, a whole number of
        // spacings in it)
        const label m = std::max(label(1), layout.sectors);
        const label nSector = std::max
        (
            label(m > 1 ? 1 : 3),
            label(std::round(constant::mathematical::twoPi*r/(dx*m)))
        );
        const label nTheta = m*nSector;
        const scalar dTheta = constant::mathematical::twoPi/nTheta;
        for (const scalar z : zs)
        {
            for (label k = 0; k < nSector; ++k)
            {
                // Stagger alternate layers by half a spacing
                const scalar theta = (k + 0.5*(layer % 2))*dTheta;
                vec3 x = centre_;
                x[e1] += r*std::cos(theta);
                x[e2] += r*std::sin(theta);
                if (domain_.dimension() == 3)
                {
                    x[ax] = z;
                }
                x0.push_back(x);
                volume.push_back(r*dTheta*dn*axialDepth);
            }
        }
    }
}


void Foam::slurry::cylinderWall::surface
(
    std::vector<vec3>& points,
    std::vector<std::vector<label>>& faces
) const
{
    const int ax = coordinateAxis(axis_);
    const int e1 = (ax + 1) % 3, e2 = (ax + 2) % 3;
    const scalar c = centre_[ax];
    const scalar z0 =
        domain_.dimension() == 3
      ? std::max(domain_.min()[ax], c + a0_) : -0.2*radius_;
    const scalar z1 =
        domain_.dimension() == 3
      ? std::min(domain_.max()[ax], c + a1_) : 0.2*radius_;
    const label nSeg = 96;
    const label start = label(points.size());
    for (label k = 0; k < nSeg; ++k)
    {
        const scalar theta = constant::mathematical::twoPi*k/nSeg;
        for (const scalar z : {z0, z1})
        {
            vec3 p = centre_;
            p[e1] += radius_*std::cos(theta);
            p[e2] += radius_*std::sin(theta);
            p[ax] = z;
            points.push_back(p);
        }
    }
    for (label k = 0; k < nSeg; ++k)
    {
        const label a = start + 2*k, b = start + 2*((k + 1) % nSeg);
        faces.push_back({a, b, b + 1, a + 1});
    }
    // The end faces within the domain
    if (closed_ && c + a0_ > domain_.min()[ax])
    {
        std::vector<label> bottom;
        for (label k = nSeg - 1; k >= 0; --k)
        {
            bottom.push_back(start + 2*k);
        }
        faces.push_back(bottom);
    }
    if (closed_ && c + a1_ < domain_.max()[ax])
    {
        std::vector<label> top;
        for (label k = 0; k < nSeg; ++k)
        {
            top.push_back(start + 2*k + 1);
        }
        faces.push_back(top);
    }
}


void Foam::slurry::cylinderWall::writeInfo(Ostream& os) const
{
    os  << "cylinder radius " << radius_ << ", centre (" << centre_[0] << ' '
        << centre_[1] << ' ' << centre_[2] << "), fluid "
        << (fluidInside_ ? "inside" : "outside") << ", ";
    if (closed_)
    {
        os  << "closed from " << a0_ << " to " << a1_ << " along the axis, ";
    }
    motion_.writeInfo(os);
}


// ************************************************************************* //
