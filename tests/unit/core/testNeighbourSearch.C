/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the domain box and the neighbour search, against
  a brute-force minimum-image search
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "randomPoints.H"
#include "verletList.H"

#include <algorithm>
#include <random>
#include <set>

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam::slurry;
using slurryTest::randomPoints;

namespace
{


//- Brute-force pairs within rc by minimum image
std::set<std::pair<std::size_t, std::size_t>>
brutePairs(const domainBox& box, const std::vector<vec3>& x, double rc)
{
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            if (i != j && box.separation(x[i], x[j]).norm() < rc)
            {
                pairs.insert({i, j});
            }
        }
    }
    return pairs;
}


void checkAgainstBruteForce(const domainBox& box, double rc, int seed)
{
    const auto x = randomPoints(box, 600, seed);
    cellLinkedList cells(box, rc);
    cells.build(x.data(), x.size());

    // (the Verlet list without a skin: the pairs within rc exactly)
    verletList list(box, rc, 0);
    list.build(x.data(), x.size());

    std::set<std::pair<std::size_t, std::size_t>> found;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            EXPECT_TRUE(found.insert({i, list[k]}).second)
                << "pair listed twice";
        }
        // The separation handed to the visitor is the minimum image
        cells.forNeighbours
        (
            i, x.data(),
            [&](std::size_t j, const vec3& d, double r2)
            {
                const vec3 ref = box.separation(x[i], x[j]);
                EXPECT_NEAR((d - ref).norm(), 0, 1e-12);
                EXPECT_NEAR(r2, ref.squaredNorm(), 1e-12);
            }
        );
    }
    EXPECT_EQ(found, brutePairs(box, x, rc));
    EXPECT_GT(found.size(), 0u);
}

} // End anonymous namespace


TEST(domainBox, minimumImageAndWrap)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 2, 3), {true, false, true}, 3);
    const vec3 d = box.separation(vec3(0.95, 0.5, 0.1), vec3(0.05, 0.1, 2.9));
    EXPECT_NEAR(d[0], -0.1, 1e-14);
    EXPECT_NEAR(d[1], 0.4, 1e-14);
    EXPECT_NEAR(d[2], 0.2, 1e-14);

    vec3 x(1.25, 0.5, -0.5);
    box.wrap(x);
    EXPECT_NEAR(x[0], 0.25, 1e-14);
    EXPECT_NEAR(x[2], 2.5, 1e-14);
    EXPECT_TRUE(box.contains(x));
    EXPECT_FALSE(box.contains(vec3(0.5, 2.1, 1)));
    EXPECT_FALSE(box.contains(vec3(0.5, NAN, 1)));
}


TEST(cellLinkedList, boundedBox3D)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 1), {false, false, false}, 3);
    checkAgainstBruteForce(box, 0.12, 1);
}


TEST(cellLinkedList, fullyPeriodic3D)
{
    domainBox box(vec3(-1, 0, 0), vec3(0, 1, 2), {true, true, true}, 3);
    checkAgainstBruteForce(box, 0.15, 2);
}


TEST(cellLinkedList, mixedPeriodic2D)
{
    domainBox box(vec3(0, 0, 0), vec3(2, 1, 0), {true, false, false}, 2);
    checkAgainstBruteForce(box, 0.1, 3);
}


TEST(cellLinkedList, thinPeriodicSlab)
{
    // 2 cells along the periodic z axis: separations folded
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 0.25), {false, false, true}, 3);
    checkAgainstBruteForce(box, 0.12, 4);
}


TEST(cellLinkedList, rejectsShortPeriodicAxis)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 0.15), {false, false, true}, 3);
    EXPECT_THROW(cellLinkedList(box, 0.1), std::invalid_argument);
    EXPECT_THROW(cellLinkedList(box, 0.0), std::invalid_argument);
}


TEST(cellLinkedList, orderGroupsCells)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 1), {false, false, false}, 3);
    const auto x = randomPoints(box, 500, 5);
    cellLinkedList cells(box, 0.2);
    cells.build(x.data(), x.size());
    const auto& order = cells.order();
    ASSERT_EQ(order.size(), x.size());
    std::int64_t last = -1;
    for (std::size_t k : order)
    {
        const std::int64_t c = cells.cellIndex(x[k]);
        EXPECT_GE(c, last);
        last = c;
    }
}


// ************************************************************************* //
