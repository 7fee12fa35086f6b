/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the random start packing in an annulus
  (packAnnulusRandomly): a viscometer gap's sector (periodic in angle and
  along z), the whole ring and a 2D plane are packed at the volume
  fractions of 30 and 65 wt% solids with every centre in the region and
  every pair, periodic images included, at least the distance apart by a
  brute-force count of its own; the packing has no rings (the centres'
  radii spread), is reproducible by its seed and the same on any thread
  count; an unreachable fraction is reported as not converged and a
  region the cells cannot serve is refused
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "randomAnnulusPacking.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam::slurry;

namespace
{

const double pi = 3.14159265358979323846;

// The viscometer of the tutorials: bob 7 mm, gap 0.593 mm, 100 um spheres
const double Ri = 0.007;
const double Ro = 0.0075929;
const double d = 1e-4;
const double D = 1.02*d;

annulusRegion gapSector(const double angleDeg, const double depth)
{
    annulusRegion g;
    g.rMin = Ri + 0.5*d;
    g.rMax = Ro - 0.5*d;
    g.angle = angleDeg*pi/180;
    g.zMin = 0;
    g.zMax = depth;
    g.periodicZ = depth > 0;
    return g;
}

//- Spheres of a volume fraction in the gap's sector (2D: discs' area)
long countOf(const annulusRegion& g, const double phi, const double depth)
{
    const double area = 0.5*g.angle*(Ro*Ro - Ri*Ri);
    return depth > 0
        ? std::lround(phi*area*depth/(pi*d*d*d/6))
        : std::lround(phi*area/(pi*d*d/4));
}

//- Every pair and every image (turns and shifts -1..1), all pairs
double bruteClosest(const annulusRegion& g, const std::vector<vec3>& x)
{
    const bool ring = g.angle > 2*pi*(1 - 1e-12);
    const double L = g.zMax - g.zMin;
    double best = 1e300;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            for (int t = (ring ? 0 : -1); t <= (ring ? 0 : 1); ++t)
            {
                const double c = std::cos(t*g.angle), s = std::sin(t*g.angle);
                const vec3 p(c*x[j].x() - s*x[j].y(), s*x[j].x() + c*x[j].y(), x[j].z());
                for (int k = (g.periodicZ ? -1 : 0); k <= (g.periodicZ ? 1 : 0); ++k)
                {
                    if (i == j && t == 0 && k == 0)
                    {
                        continue;
                    }
                    const vec3 q = p + vec3(0, 0, k*L);
                    best = std::min(best, (x[i] - q).norm());
                }
            }
        }
    }
    return best;
}

void expectInRegion(const annulusRegion& g, const std::vector<vec3>& x)
{
    for (const vec3& p : x)
    {
        const double r = std::hypot(p.x(), p.y());
        double theta = std::atan2(p.y(), p.x());
        if (theta < 0) { theta += 2*pi; }
        EXPECT_GE(r, g.rMin*(1 - 1e-12));
        EXPECT_LE(r, g.rMax*(1 + 1e-12));
        EXPECT_LT(theta, g.angle*(1 + 1e-12));
        EXPECT_GE(p.z(), g.zMin);
        EXPECT_LE(p.z(), g.zMax);
    }
}

//- Distinct radii to 1e-3 d
std::size_t distinctRadii(const std::vector<vec3>& x)
{
    std::set<long> radii;
    for (const vec3& p : x)
    {
        radii.insert(std::lround(std::hypot(p.x(), p.y())/(1e-3*d)));
    }
    return radii.size();
}

} // End anonymous namespace


TEST(randomAnnulusPacking, sectorOf65wtPercentIsApartWithImages)
{
    // 65 wt% of 2650 kg/m^3 in water: volume fraction 0.412; a 15 deg
    // sector 10 d deep (the viscometer's sector3D)
    const double depth = 10*d;
    const annulusRegion g = gapSector(15, depth);
    ASSERT_EQ(g.check(D), "");
    const long n = countOf(g, 0.412, depth);
    const randomPacking p = packAnnulusRandomly(g, n, D, 1);
    ASSERT_TRUE(p.converged) << p.sweeps << " sweeps, closest " << p.closest/d;
    ASSERT_EQ(long(p.centres.size()), n);
    expectInRegion(g, p.centres);
    const double brute = bruteClosest(g, p.centres);
    EXPECT_GE(brute, D*(1 - 1e-12));
    EXPECT_NEAR(closestCentres(g, p.centres, 2*D), brute, 1e-15);
    // (a lattice has as many radii as rings, 5 here; the random packing
    // one per centre but for those that touch the bob or the cup)
    EXPECT_GT(distinctRadii(p.centres), std::size_t(n/2));
    std::cout << "    " << n << " spheres, " << distinctRadii(p.centres)
        << " radii, " << p.sweeps << " sweeps" << std::endl;
}


TEST(randomAnnulusPacking, wholeRingAnd2DPlane)
{
    // The whole ring, one sphere deep (z periodic), 30 wt% (0.139)
    annulusRegion ring = gapSector(360, 1.5*d);
    const long n = countOf(ring, 0.139, 1.5*d);
    const randomPacking p = packAnnulusRandomly(ring, n, D, 7);
    ASSERT_TRUE(p.converged);
    expectInRegion(ring, p.centres);
    EXPECT_GE(bruteClosest(ring, p.centres), D*(1 - 1e-12));

    // 2D: discs at an area fraction of 0.41 in a 45 deg sector
    const annulusRegion plane = gapSector(45, 0);
    const long m = countOf(plane, 0.41, 0);
    const randomPacking q = packAnnulusRandomly(plane, m, D, 3);
    ASSERT_TRUE(q.converged);
    expectInRegion(plane, q.centres);
    for (const vec3& c : q.centres)
    {
        EXPECT_EQ(c.z(), 0);
    }
    EXPECT_GE(bruteClosest(plane, q.centres), D*(1 - 1e-12));
}


TEST(randomAnnulusPacking, reproducibleBySeedOnAnyThreadCount)
{
    const annulusRegion g = gapSector(30, 6*d);
    const long n = countOf(g, 0.3, 6*d);
    const randomPacking a = packAnnulusRandomly(g, n, D, 11);
    const randomPacking b = packAnnulusRandomly(g, n, D, 12);
    ASSERT_TRUE(a.converged && b.converged);
    EXPECT_GT((a.centres[0] - b.centres[0]).norm(), 1e-3*d);
#ifdef _OPENMP
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const randomPacking one = packAnnulusRandomly(g, n, D, 11);
    omp_set_num_threads(std::max(2, threads));
    const randomPacking two = packAnnulusRandomly(g, n, D, 11);
    omp_set_num_threads(threads);
    ASSERT_EQ(one.centres.size(), two.centres.size());
    for (std::size_t i = 0; i < one.centres.size(); ++i)
    {
        ASSERT_EQ(one.centres[i], two.centres[i]) << i;
        ASSERT_EQ(one.centres[i], a.centres[i]) << i;
    }
#endif
}


TEST(randomAnnulusPacking, unreachableFractionIsNotConverged)
{
    // 0.70 exceeds random close packing (0.64) even without clearance
    const annulusRegion g = gapSector(5, 6*d);
    const randomPacking p =
        packAnnulusRandomly(g, countOf(g, 0.70, 6*d), D, 1, 300);
    EXPECT_FALSE(p.converged);
    EXPECT_LT(p.closest, D);
    EXPECT_EQ(p.sweeps, 300);

    // Left to itself it stops as jammed
    const randomPacking q =
        packAnnulusRandomly(g, countOf(g, 0.70, 6*d), D, 1);
    EXPECT_FALSE(q.converged);
    EXPECT_TRUE(q.stalled);
    EXPECT_LT(q.sweeps, 20000);
    std::cout << "    0.70: jammed after " << q.sweeps << " sweeps, closest "
        << q.closest/d << " d" << std::endl;
}


TEST(randomAnnulusPacking, regionsTheCellsCannotServeAreRefused)
{
    annulusRegion axis = gapSector(15, 6*d);
    axis.rMin = 0.5*d;
    EXPECT_NE(axis.check(D).find("axis"), std::string::npos);

    const annulusRegion thin = gapSector(15, 0.5*d);
    EXPECT_NE(thin.check(D).find("periodic"), std::string::npos);

    const annulusRegion sliver = gapSector(0.5, 6*d);
    EXPECT_NE(sliver.check(D).find("narrower"), std::string::npos);

    EXPECT_EQ(gapSector(15, 6*d).check(D), "");
}


// ************************************************************************* //
