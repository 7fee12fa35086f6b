/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the Verlet list (verletList): the pairs within
  cut-off + skin against a brute-force minimum-image search (also with
  rows restricted to the first particles), rows sorted ascending and
  independent of the thread count, the rebuild criterion
  (skin/2, minimum image, count), and the skin reduced on a thin periodic
  axis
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


std::set<std::pair<std::size_t, std::size_t>> listPairs(const verletList& l)
{
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < l.size(); ++i)
    {
        for (std::size_t k = l.begin(i); k < l.end(i); ++k)
        {
            pairs.insert({i, l[k]});
        }
    }
    return pairs;
}

} // End anonymous namespace


TEST(verletList, pairsWithinCutoffPlusSkinSorted)
{
    for (const int dim : {2, 3})
    {
        const domainBox box
        (
            vec3::Zero(), vec3(1, 1.2, dim == 3 ? 0.9 : 0),
            {true, false, true}, dim
        );
        const std::vector<vec3> x = randomPoints(box, dim == 2 ? 1500 : 2500, 7);
        const double rc = 0.08, skin = 0.03;
        verletList l(box, rc, skin);
        EXPECT_DOUBLE_EQ(l.skin(), skin);
        l.build(x.data(), x.size());

        std::set<std::pair<std::size_t, std::size_t>> brute;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            for (std::size_t j = 0; j < x.size(); ++j)
            {
                if (i != j && box.separation(x[i], x[j]).norm() < rc + skin)
                {
                    brute.insert({i, j});
                }
            }
        }
        EXPECT_EQ(listPairs(l), brute) << dim << "D";
        for (std::size_t i = 0; i < l.size(); ++i)
        {
            for (std::size_t k = l.begin(i) + 1; k < l.end(i); ++k)
            {
                ASSERT_LT(l[k - 1], l[k]) << "row " << i << " not ascending";
            }
        }

        // Rows from nFirst on: only the neighbours below nFirst
        const std::size_t nFirst = x.size()/3;
        verletList part(box, rc, skin);
        part.build(x.data(), x.size(), nFirst);
        std::set<std::pair<std::size_t, std::size_t>> expected;
        for (const auto& p : brute)
        {
            if (p.first < nFirst || p.second < nFirst)
            {
                expected.insert(p);
            }
        }
        EXPECT_EQ(listPairs(part), expected) << dim << "D, nFirst";
    }
}


TEST(verletList, rowsIndependentOfThreads)
{
    const domainBox box(vec3::Zero(), vec3(1, 1, 1), {true, true, true}, 3);
    const std::vector<vec3> x = randomPoints(box, 20000, 3);
    verletList one(box, 0.06, 0.02), many(box, 0.06, 0.02);
    #ifdef _OPENMP
    const int nt = omp_get_max_threads();
    omp_set_num_threads(1);
    one.build(x.data(), x.size(), 15000);
    omp_set_num_threads(std::max(nt, 2));
    many.build(x.data(), x.size(), 15000);
    omp_set_num_threads(nt);
    #else
    one.build(x.data(), x.size(), 15000);
    many.build(x.data(), x.size(), 15000);
    #endif
    ASSERT_EQ(one.nPairs(), many.nPairs());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        ASSERT_EQ(one.begin(i), many.begin(i));
    }
    for (std::size_t k = 0; k < one.nPairs(); ++k)
    {
        ASSERT_EQ(one[k], many[k]);
    }
}


TEST(verletList, rebuildCriterion)
{
    const domainBox box(vec3::Zero(), vec3(1, 1, 0), {true, false, false}, 2);
    std::vector<vec3> x = randomPoints(box, 500, 11);
    const double skin = 0.02;
    verletList l(box, 0.05, skin);
    EXPECT_TRUE(l.needsBuild(x.data(), x.size())) << "not built yet";
    l.build(x.data(), x.size());
    EXPECT_EQ(l.nBuilds(), 1u);
    EXPECT_FALSE(l.needsBuild(x.data(), x.size()));

    // Just under skin/2: kept; just over: built again
    std::vector<vec3> y = x;
    y[17][1] += 0.49*skin;
    EXPECT_FALSE(l.needsBuild(y.data(), y.size()));
    y[17][1] += 0.02*skin;
    EXPECT_TRUE(l.needsBuild(y.data(), y.size()));

    // A wrap across the periodic side is no displacement
    y = x;
    y[3][0] += 1;
    EXPECT_FALSE(l.needsBuild(y.data(), y.size()));

    // Another count
    y = x;
    y.pop_back();
    EXPECT_TRUE(l.needsBuild(y.data(), y.size()));

    l.invalidate();
    EXPECT_TRUE(l.needsBuild(x.data(), x.size()));

    // No skin: always built again
    verletList l0(box, 0.05, 0);
    l0.build(x.data(), x.size());
    EXPECT_TRUE(l0.needsBuild(x.data(), x.size()));
}


TEST(verletList, skinReducedOnThinPeriodicAxis)
{
    // Periodic length 0.25: two (cut-off + skin) must fit, so the skin
    // of 0.1 is cut to about 0.025
    const domainBox box(vec3::Zero(), vec3(0.25, 1, 0), {true, false, false}, 2);
    verletList l(box, 0.1, 0.1);
    EXPECT_LT(l.skin(), 0.025);
    EXPECT_GT(l.skin(), 0.0249);

    // Still exact: pairs within cut-off + skin by minimum image
    const std::vector<vec3> x = randomPoints(box, 400, 5);
    l.build(x.data(), x.size());
    std::size_t brute = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            if (i != j && box.separation(x[i], x[j]).norm() < 0.1 + l.skin())
            {
                ++brute;
            }
        }
    }
    EXPECT_EQ(l.nPairs(), brute);

    EXPECT_THROW(verletList(box, 0.1, -1), std::invalid_argument);
}


// ************************************************************************* //
