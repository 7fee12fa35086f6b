/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the solids' start packing under the bob
  (ringPacking.H): the rings and layers placed point by point as
  fillParticles places them (a sector's images included), their closest
  pair by brute force against the packing's bound, the volume fraction
  and the clearance from the cup, its bottom and the bob's end
\*---------------------------------------------------------------------------*/

#include "viscometerTestTools.H"
#include "ringPacking.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace Foam::slurry;

namespace
{

const double pi = 3.14159265358979323846;

struct point { double x, y, z; };

//- As fillParticles' annulus with rings, layers and an angle: ring k at
//  firstRing + k dr, round(angle r/s) spheres at (j + (k + l)/2 mod 1)
//  angle/n, layer l at zFirst + l dz
std::vector<point> centres(const ringPacking& p, const double angle)
{
    std::vector<point> x;
    for (int l = 0; l < p.layers; ++l)
    {
        const double z = p.zFirst + l*p.layerSpacing();
        for (int k = 0; k < p.rings; ++k)
        {
            const double r = p.firstRing + k*p.ringSpacing();
            const int n = spheresOnRing(r, p.spacing, angle);
            const int turn = (k + l) % 2;
            for (int j = 0; j < n; ++j)
            {
                const double a = (j + 0.5*turn)*angle/n;
                x.push_back({r*std::cos(a), r*std::sin(a), z});
            }
        }
    }
    return x;
}

//- Closest pair by brute force, with every turned copy of a sector
//  (points sorted by height: only those closer in z than the best so far)
double closestPair(std::vector<point> x, const double angle)
{
    std::sort
    (
        x.begin(), x.end(),
        [](const point& p, const point& q) { return p.z < q.z; }
    );
    const int S = int(std::lround(2*pi/angle));
    double best = std::numeric_limits<double>::max();
    for (std::size_t a = 0; a < x.size(); ++a)
    {
        for (int k = 0; k < S; ++k)
        {
            const double c = std::cos(k*angle), s = std::sin(k*angle);
            const double ax = c*x[a].x - s*x[a].y, ay = s*x[a].x + c*x[a].y;
            // (the pairs of a and later points; a turned copy of a with an
            // earlier point is the same pair as that point's with a)
            for (std::size_t b = (k == 0 ? a + 1 : a); b < x.size(); ++b)
            {
                const double dz = x[b].z - x[a].z;
                if (dz >= best)
                {
                    break;
                }
                const double dx = ax - x[b].x, dy = ay - x[b].y;
                best = std::min(best, std::sqrt(dx*dx + dy*dy + dz*dz));
            }
        }
    }
    return best;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

// The tutorials' cup (Ro 7.59 mm) over a bottom gap of 1.19 mm, 100 um
// spheres at 30 and 50 wt% (volume fractions 0.139, 0.274), in a 15 and a
// 90 degree sector: within 1 % of the fraction, clear of the walls, the
// closest pair no nearer than the bound and the bound at least 1.02 d
TEST(discRings, fillsUnderTheBob)
{
    const double Ro = 0.0075929, H = 0.0011858, d = 1e-4;
    const double zTop = -0.51*d;
    for (const double angleDeg : {15.0, 90.0})
    {
        for (const double phi : {0.139, 0.274})
        {
            SCOPED_TRACE
            (
                "angle " + std::to_string(angleDeg) + ", phi "
              + std::to_string(phi)
            );
            const double angle = angleDeg*pi/180;
            const ringPacking p =
                packDiscRings(Ro, -H, H, zTop, d, phi, angle);
            ASSERT_GT(p.count, 0);
            const std::vector<point> x = centres(p, angle);
            ASSERT_EQ(long(x.size()), p.count);
            const double region = 0.5*angle*Ro*Ro*H;
            EXPECT_NEAR(x.size()*pi*d*d*d/6/region, p.volumeFraction, 1e-12);
            EXPECT_LT(std::abs(p.volumeFraction/phi - 1), 0.01);
            for (const point& q : x)
            {
                EXPECT_LE(std::hypot(q.x, q.y), Ro - 0.5*d*(1 - 1e-12));
                EXPECT_GE(q.z, -H + 0.5*d*(1 - 1e-12));
                EXPECT_LE(q.z, zTop*(1 - 1e-12));
            }
            const double closest = closestPair(x, angle);
            EXPECT_GE(closest, p.closest*(1 - 1e-12));
            EXPECT_GE(p.closest, packingClearance*d);
        }
    }
}


// A fraction beyond the lattice's reach does not fit: the bound says so
TEST(discRings, reportsWhatDoesNotFit)
{
    const ringPacking p =
        packDiscRings(0.0075929, -0.0011858, 0.0011858, -0.51e-4, 1e-4, 0.6, pi/12);
    EXPECT_TRUE(p.count == 0 || p.closest < packingClearance*1e-4 || std::abs(p.volumeFraction/0.6 - 1) > 0.01);
}


// ************************************************************************* //
