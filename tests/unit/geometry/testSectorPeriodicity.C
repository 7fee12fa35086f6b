/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    sectorPeriodicity: wrapping into the sector turns positions and
    vectors alike, and the images across the seams hold every neighbour
    that a brute-force search over all turned copies finds.

\*---------------------------------------------------------------------------*/

#include "sectorPeriodicity.H"

#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include <set>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

const double pi = 3.14159265358979323846;

vec3 polar(double r, double deg, double z)
{
    return vec3(r*std::cos(deg*pi/180), r*std::sin(deg*pi/180), z);
}

double angleOf(const vec3& x)
{
    double t = std::atan2(x[1], x[0])*180/pi;
    return t < 0 ? t + 360 : t;
}

} // End anonymous namespace


TEST(sectorPeriodicity, wrapTurnsPositionsAndVectorsIntoTheSector)
{
    const sectorPeriodicity S(vec3::Zero(), 2, 30);
    EXPECT_EQ(S.sectors(), 12);
    double worst = 0;
    for (const double deg : {-5.0, 0.0, 29.999, 30.0, 40.0, 185.0, 359.0})
    {
        const vec3 x0 = polar(1.5, deg, 0.25);
        vec3 x = x0;
        const int k = S.wrap(x);
        const double t = angleOf(x);
        EXPECT_GE(t, 0);
        EXPECT_LT(t, 30);
        EXPECT_NEAR(x.head<2>().norm(), 1.5, 1e-14);
        EXPECT_DOUBLE_EQ(x[2], 0.25);
        // The same turn applied to the position as a vector
        worst = std::max(worst, (S.turned(x0, k) - x).norm());
    }
    std::cout << "    wrap: largest mismatch of the returned turn "
        << worst << " m" << std::endl;
    EXPECT_LT(worst, 1e-14);
}


TEST(sectorPeriodicity, imagesHoldEveryNeighbourAcrossTheSeams)
{
    // Points of the sector 0..30 deg between radii 0.8 and 1.2 (and a few
    // near the seams), cut-off 0.15: every pair closer than the cut-off
    // in some turned copy must be among the images
    const double angle = 30, cutoff = 0.15;
    const sectorPeriodicity S(vec3(0.1, -0.2, 0), 2, angle);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> r(0.8, 1.2), t(0, angle);
    std::vector<vec3> x;
    for (int i = 0; i < 600; ++i)
    {
        x.push_back(S.origin() + polar(r(gen), t(gen), 0));
    }
    for (int i = 0; i < 40; ++i)
    {
        x.push_back(S.origin() + polar(r(gen), 1e-3*i, 0));
        x.push_back(S.origin() + polar(r(gen), angle - 1e-3*(i + 1), 0));
    }

    std::vector<std::uint32_t> source;
    std::vector<int> turn;
    S.images(x.data(), x.size(), cutoff, source, turn);
    std::set<std::pair<std::uint32_t, int>> listed;
    for (std::size_t g = 0; g < source.size(); ++g)
    {
        EXPECT_TRUE(listed.insert({source[g], turn[g]}).second)
            << "duplicate image";
        const vec3 y = S.origin() + S.turned(x[source[g]] - S.origin(), turn[g]);
        // (outside, up to round-off for a point exactly on a seam)
        const double deg = angleOf(y - S.origin());
        EXPECT_FALSE(deg > 1e-9 && deg < angle - 1e-9)
            << "an image inside the sector: source " << source[g] << " turn "
            << turn[g] << " at " << angleOf(y - S.origin()) << " deg";
    }

    std::size_t needed = 0, missing = 0;
    for (std::size_t a = 0; a < x.size(); ++a)
    {
        for (std::size_t b = 0; b < x.size(); ++b)
        {
            for (int k = 1; k < S.sectors(); ++k)
            {
                const int kk = (2*k <= S.sectors()) ? k : k - int(S.sectors());
                const vec3 y = S.origin() + S.turned(x[b] - S.origin(), kk);
                if ((y - x[a]).norm() < cutoff)
                {
                    ++needed;
                    missing += listed.count({std::uint32_t(b), kk}) == 0;
                }
            }
        }
    }
    std::cout << "    images: " << source.size() << " of " << x.size()
        << " points; " << needed << " pairs across the seams, "
        << missing << " missing" << std::endl;
    EXPECT_GT(needed, 0u);
    EXPECT_EQ(missing, 0u);
}


TEST(sectorPeriodicity, turnsComposeToTheWholeCircle)
{
    const sectorPeriodicity S(vec3::Zero(), 0, 45);    // about x
    const vec3 v(0.3, 1.0, -0.4);
    vec3 w = v;
    for (int k = 0; k < S.sectors(); ++k)
    {
        w = S.turned(w, 1);
    }
    EXPECT_LT((w - v).norm(), 1e-14);
    EXPECT_DOUBLE_EQ(S.turned(v, 1)[0], 0.3);   // (the axial part stays)
    EXPECT_LT((S.turned(S.turned(v, 3), -3) - v).norm(), 1e-14);
}


// ************************************************************************* //
