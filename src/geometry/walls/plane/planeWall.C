/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "planeWall.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(planeWall, 0);
    addToRunTimeSelectionTable(wall, planeWall, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::planeWall::planeWall
(
    const word& name,
    const dictionary& dict,
    const domainBox& domain
)
:
    wall(name, dict, domain)
{
    input::checkEntries(dict, {"type", "point", "normal", "motion"});
    const vector p = input::readVector(dict, "point", "point on the plane [m]");
    const vector n = input::readVector(dict, "normal", "plane normal");
    if (mag(n) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'normal' in dictionary " << dict.name()
            << " is a zero vector" << nl << exit(FatalIOError);
    }
    point_ = vec3(p.x(), p.y(), p.z());
    normal_ = vec3(n.x(), n.y(), n.z()).normalized();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::slurry::wall::dummyLayout Foam::slurry::planeWall::fitLayout
(
    const vec3* x,
    const std::size_t n,
    const scalar dx
) const
{
    dummyLayout L{dx, 0.5*dx, vec3::Constant(0.5), false};
    // The row of fluid particles nearest the wall
    scalar dMin = VGREAT;
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar d = signedDistance0(x[i]);
        if (d > 0)
        {
            dMin = min(dMin, d);
        }
    }
    if (dMin == VGREAT)
    {
        return L;
    }
    scalar sum = 0;
    label count = 0;
    std::size_t first = n;
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar d = signedDistance0(x[i]);
        if (d > 0 && d < dMin + 0.25*dx)
        {
            sum += d;
            ++count;
            first = min(first, i);
        }
    }
    const scalar d0 = sum/count;

    // The next row: its distance gives the row spacing to continue
    scalar d1 = VGREAT;
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar d = signedDistance0(x[i]);
        if (d > dMin + 0.25*dx)
        {
            d1 = min(d1, d);
        }
    }
    L.spacing = (d1 < d0 + 2*dx) ? d1 - d0 : 2*d0;
    L.firstDepth = max(L.spacing - d0, 0.1*dx);
    L.stagger = (L.spacing < 0.95*dx);
    for (int k = 0; k < 3; ++k)
    {
        const scalar s = (x[first][k] - domain_.min()[k])/dx;
        L.offset[k] = s - std::floor(s);
    }
    return L;
}


void Foam::slurry::planeWall::dummyParticles
(
    const scalar dx,
    const scalar depth,
    const dummyLayout& layout,
    std::vector<vec3>& x0,
    std::vector<scalar>& volume
) const
{
    const int a = coordinateAxis(normal_);
    if (a < 0 || a >= domain_.dimension())
    {
        FatalErrorInFunction
            << "Plane wall '" << name_ << "': dummy particles need a normal"
            << " along a coordinate axis of the " << domain_.dimension()
            << "D domain" << exit(FatalError);
    }

    // Lattice counts along the tangential axes of the domain
    int t[2] = {(a + 1) % 3, (a + 2) % 3};
    label n[2] = {1, 1};
    for (int k = 0; k < 2; ++k)
    {
        if (t[k] < domain_.dimension())
        {
            n[k] = label(std::floor(domain_.length()[t[k]]/dx + 0.5));
        }
    }
    const scalar dn = layout.spacing;
    const label nLayers =
        label(std::floor((depth - layout.firstDepth)/dn + 1e-9)) + 1;
    const scalar cellVolume = std::pow(dx, domain_.dimension() - 1)*dn;

    for (label layer = 0; layer < nLayers; ++layer)
    {
        // Hexagonal: the first layer alternates with the fluid's first row
        const scalar shift = layout.stagger ? 0.5*((layer + 1) % 2) : 0;
        for (label i = 0; i < n[0]; ++i)
        {
            for (label j = 0; j < n[1]; ++j)
            {
                vec3 x = vec3::Zero();
                x[a] = point_[a] - normal_[a]*(layout.firstDepth + layer*dn);
                const label ij[2] = {i, j};
                for (int k = 0; k < 2; ++k)
                {
                    if (t[k] < domain_.dimension())
                    {
                        x[t[k]] =
                            domain_.min()[t[k]]
                          + (ij[k] + layout.offset[t[k]] + shift)*dx;
                    }
                }
                x0.push_back(x);
                volume.push_back(cellVolume);
            }
        }
    }
}


void Foam::slurry::planeWall::surface
(
    std::vector<vec3>& points,
    std::vector<std::vector<label>>& faces
) const
{
    // A rectangle over the box, through the plane's point
    const int a = std::max(0, coordinateAxis(normal_));
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const vec3& lo = domain_.min();
    const vec3& hi = domain_.max();
    const scalar w = 0.05*domain_.length().head(2).maxCoeff();
    auto lim = [&](int k, bool upper)
    {
        if (k == 2 && domain_.dimension() == 2) return upper ? w : -w;
        return upper ? hi[k] : lo[k];
    };
    const label start = label(points.size());
    for (const auto& bc : {std::pair<bool, bool>(false, false), {true, false},
                           {true, true}, {false, true}})
    {
        vec3 p;
        p[a] = point_[a];
        p[b] = lim(b, bc.first);
        p[c] = lim(c, bc.second);
        points.push_back(p);
    }
    faces.push_back({start, start + 1, start + 2, start + 3});
}


void Foam::slurry::planeWall::writeInfo(Ostream& os) const
{
    os  << "plane through (" << point_[0] << ' ' << point_[1] << ' '
        << point_[2] << "), fluid side normal (" << normal_[0] << ' '
        << normal_[1] << ' ' << normal_[2] << "), ";
    motion_.writeInfo(os);
}


// ************************************************************************* //
