/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the solids' start packing in the viscometer gap
  (ringPacking.H): the packing is built point by point as fillParticles
  places it, and its closest pair, volume fraction and wall clearance are
  measured by brute force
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

//- The centres as fillParticles places them (annulus with rings,
//  perRing and, in 3D, layers over [0, depth)): ring k's spheres at
//  (j + (k + l)/2 mod 1) 2 pi/perRing
std::vector<point> centres(const ringPacking& p, const double depth)
{
    std::vector<point> x;
    const int nl = depth > 0 ? p.layers : 1;
    for (int l = 0; l < nl; ++l)
    {
        const double z = depth > 0 ? (l + 0.5)*depth/nl : 0;
        for (int k = 0; k < p.rings; ++k)
        {
            const double r = p.firstRing + k*p.ringSpacing();
            const int turn = (k + l) % 2;
            for (int j = 0; j < p.perRing; ++j)
            {
                const double a = (j + 0.5*turn)*2*pi/p.perRing;
                x.push_back({r*std::cos(a), r*std::sin(a), z});
            }
        }
    }
    return x;
}

//- Closest pair by brute force, periodic along z over depth (> 0)
double closestPair(const std::vector<point>& x, const double depth)
{
    double best = std::numeric_limits<double>::max();
    for (std::size_t a = 0; a < x.size(); ++a)
    {
        for (std::size_t b = a + 1; b < x.size(); ++b)
        {
            double dz = std::abs(x[a].z - x[b].z);
            if (depth > 0)
            {
                dz = std::min(dz, depth - dz);
            }
            const double dx = x[a].x - x[b].x, dy = x[a].y - x[b].y;
            best = std::min(best, std::sqrt(dx*dx + dy*dy + dz*dz));
        }
    }
    return best;
}

// The tutorials' gap: DIN 53019, Ri 7 mm, 100 um solids (5.9 d across)
const double Ri = 0.007, Ro = 0.0075929, d = 1e-4;

//- The paper's mass fractions as volume fractions (2650 in 1000 kg/m^3)
double volumeFraction(const double c)
{
    return (c/2650)/(c/2650 + (1 - c)/1000);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

// annulus2D at 30/50/65/80 wt% and a 3D slab of six diameters at 30/50/65
// wt%: the fraction within 1 %, the centres clear of the walls, the
// closest pair as computed and at least 1.02 d apart
TEST(annulusRings, fitsThePapersConcentrations)
{
    struct scene { double c, depth; };
    const scene cases[] =
    {
        {0.3, 0}, {0.5, 0}, {0.65, 0}, {0.8, 0},
        {0.3, 6*d}, {0.5, 6*d}, {0.65, 6*d}
    };
    for (const scene& s : cases)
    {
        SCOPED_TRACE
        (
            "c " + std::to_string(s.c) + ", depth " + std::to_string(s.depth)
        );
        const double phi = volumeFraction(s.c);
        const ringPacking p = packAnnulusRings(Ri, Ro, d, phi, s.depth);
        ASSERT_GT(p.count, 0);
        const std::vector<point> x = centres(p, s.depth);
        ASSERT_EQ(long(x.size()), p.count);

        // Volume fraction of what is placed
        const double gap = pi*(Ro*Ro - Ri*Ri);
        const double placed =
            s.depth > 0
          ? x.size()*(pi*d*d*d/6)/(gap*s.depth)
          : x.size()*(pi*d*d/4)/gap;    // the discs' area fraction
        EXPECT_NEAR(placed, p.volumeFraction, 1e-12*placed);
        EXPECT_LT(std::abs(placed/phi - 1), 0.01);

        // Clear of bob and cup
        for (const point& q : x)
        {
            const double r = std::hypot(q.x, q.y);
            EXPECT_GE(r, Ri + 0.5*d*(1 - 1e-12));
            EXPECT_LE(r, Ro - 0.5*d*(1 - 1e-12));
        }

        const double closest = closestPair(x, s.depth);
        EXPECT_NEAR(p.closest, closest, 1e-9*d);
        EXPECT_GE(closest, packingClearance*d);
        if (s.depth > 0)
        {
            EXPECT_GE(p.layers, 2);
        }
    }
}


// Fractions above the densest packings of equal discs (0.9069) and spheres
// (0.7405) cannot fit: reported by the closest distance
TEST(annulusRings, reportsWhatDoesNotFit)
{
    EXPECT_LT(packAnnulusRings(Ri, Ro, d, 0.92, 0).closest, d);
    EXPECT_LT(packAnnulusRings(Ri, Ro, d, 0.75, 6*d).closest, d);

    // Solids wider than the gap: nothing placed
    const ringPacking wide = packAnnulusRings(Ri, Ri + 0.9*d, d, 0.1, 0);
    EXPECT_EQ(wide.count, 0);
}


// An odd number of layers meets its own stagger across the periodic seam:
// the closest distance counts the seam (brute force agrees)
TEST(annulusRings, closestCountsThePeriodicSeam)
{
    ringPacking p;
    p.rings = 2;
    p.perRing = 200;
    p.layers = 3;
    p.firstRing = Ri + 0.5*d;
    p.lastRing = Ri + 1.3*d;
    for (const double depth : {3.3*d, 2.4*d, 4*d})
    {
        SCOPED_TRACE("depth " + std::to_string(depth/d) + " d");
        EXPECT_NEAR
        (
            closestCentres(p, depth), closestPair(centres(p, depth), depth),
            1e-9*d
        );
    }
}


// A sector of 360/S degrees (sector3D): every ring's count a multiple of
// S, so the sector's share repeats round the axis; the fraction still
// within 1 % and the packing still fits
TEST(annulusRings, repeatsRoundTheAxisInSectors)
{
    for (const int S : {24, 12})
    {
        for (const double c : {0.3, 0.65})
        {
            SCOPED_TRACE("S " + std::to_string(S) + ", c " + std::to_string(c));
            const double phi = volumeFraction(c);
            const ringPacking p = packAnnulusRings(Ri, Ro, d, phi, 6*d, S);
            ASSERT_GT(p.count, 0);
            EXPECT_EQ(p.perRing % S, 0);
            EXPECT_LT(std::abs(p.volumeFraction/phi - 1), 0.01);
            EXPECT_GE(p.closest, packingClearance*d);
            EXPECT_NEAR(p.closest, closestPair(centres(p, 6*d), 6*d), 1e-9*d);
        }
    }
}


// ************************************************************************* //
