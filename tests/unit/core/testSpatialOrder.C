/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the Hilbert order of particles (spatialOrder):
  the curve's index is a bijection with face-neighbouring successors, the
  order a permutation that is deterministic, stable within a cell,
  independent of the thread count and more local than the row-major cell
  order
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "randomPoints.H"
#include "spatialOrder.H"
#include "cellLinkedList.H"
#include "particleSet.H"

#include <algorithm>
#include <random>

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam::slurry;
using slurryTest::randomPoints;

namespace
{


//- Every point of the 2^bits grid once, successive points face neighbours
void checkCurve(const int dim, const int bits)
{
    const std::uint32_t side = 1u << bits;
    const std::size_t nPoints = std::size_t(1) << (dim*bits);
    std::vector<std::array<std::uint32_t, 3>> at(nPoints, {side, side, side});

    const std::uint32_t sz = dim == 3 ? side : 1;
    for (std::uint32_t k = 0; k < sz; ++k)
    {
        for (std::uint32_t j = 0; j < side; ++j)
        {
            for (std::uint32_t i = 0; i < side; ++i)
            {
                const std::uint32_t c[3] = {i, j, k};
                const std::uint64_t h = spatialOrder::hilbertIndex(c, dim, bits);
                ASSERT_LT(h, nPoints);
                ASSERT_EQ(at[h][0], side) << "index " << h << " twice";
                at[h] = {i, j, k};
            }
        }
    }
    for (std::size_t h = 1; h < nPoints; ++h)
    {
        int steps = 0;
        for (int a = 0; a < 3; ++a)
        {
            steps += std::abs(int(at[h][a]) - int(at[h - 1][a]));
        }
        ASSERT_EQ(steps, 1) << "indices " << h - 1 << " and " << h
            << " are not face neighbours (dim " << dim << ", bits " << bits
            << ")";
    }
}


//- Median distance in memory between particles closer than rc
double medianPartnerDistance
(
    const domainBox& box,
    const std::vector<vec3>& x,
    double rc
)
{
    cellLinkedList cells(box, rc);
    cells.build(x.data(), x.size());
    std::vector<std::size_t> d;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        cells.forNeighbours
        (
            i, x.data(),
            [&](std::size_t j, const vec3&, double)
            {
                d.push_back(i > j ? i - j : j - i);
            }
        );
    }
    std::nth_element(d.begin(), d.begin() + d.size()/2, d.end());
    return double(d[d.size()/2]);
}


std::vector<vec3> permuted
(
    const std::vector<vec3>& x,
    const std::vector<std::size_t>& order
)
{
    std::vector<vec3> y(order.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        y[i] = x[order[i]];
    }
    return y;
}

} // End anonymous namespace


TEST(spatialOrder, hilbertIndexIsAFaceConnectedBijection)
{
    checkCurve(2, 1);
    checkCurve(2, 5);
    checkCurve(3, 1);
    checkCurve(3, 2);
    checkCurve(3, 4);
}


TEST(spatialOrder, gridCoversTheBox)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 0.5, 0.05), {true, false, false}, 3);
    spatialOrder curve(box, 0.1);
    EXPECT_EQ(curve.nCellsPerAxis()[0], 10);
    EXPECT_EQ(curve.nCellsPerAxis()[1], 5);
    EXPECT_EQ(curve.nCellsPerAxis()[2], 1);
    EXPECT_EQ(curve.bits(), 4);

    // Wrapped on the periodic axis, clamped on the bounded ones
    EXPECT_EQ(curve.key(vec3(1.05, 0.2, 0)), curve.key(vec3(0.05, 0.2, 0)));
    EXPECT_EQ(curve.key(vec3(0.3, -0.2, 0)), curve.key(vec3(0.3, 0.05, 0)));
    EXPECT_EQ(curve.key(vec3(0.3, 0.2, 9)), curve.key(vec3(0.3, 0.2, 0)));

    EXPECT_THROW(spatialOrder(box, 0), std::invalid_argument);
}


TEST(spatialOrder, orderIsAStablePermutationByCell)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 1), {false, false, false}, 3);
    const auto x = randomPoints(box, 3000, 11);
    spatialOrder curve(box, 0.1);
    const std::vector<std::size_t> order = curve.order(x.data(), x.size());

    ASSERT_EQ(order.size(), x.size());
    std::vector<std::size_t> sorted(order);
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i)
    {
        ASSERT_EQ(sorted[i], i);
    }
    for (std::size_t i = 1; i < order.size(); ++i)
    {
        const std::uint64_t a = curve.key(x[order[i - 1]]);
        const std::uint64_t b = curve.key(x[order[i]]);
        ASSERT_LE(a, b);
        if (a == b)
        {
            EXPECT_LT(order[i - 1], order[i]) << "cell not in index order";
        }
    }

    // Sorted once, the order is the identity
    const auto y = permuted(x, order);
    EXPECT_FALSE(spatialOrder::isIdentity(order));
    EXPECT_TRUE(spatialOrder::isIdentity(curve.order(y.data(), y.size())));
}


TEST(spatialOrder, orderIsIndependentOfThreadCount)
{
#ifdef _OPENMP
    domainBox box(vec3(0, 0, 0), vec3(2, 1, 1), {true, true, false}, 3);
    const auto x = randomPoints(box, 20000, 12);
    spatialOrder curve(box, 0.05);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    const auto one = curve.order(x.data(), x.size());
    omp_set_num_threads(3);
    const auto three = curve.order(x.data(), x.size());
    omp_set_num_threads(saved);
    EXPECT_EQ(one, three);
#else
    GTEST_SKIP() << "built without OpenMP";
#endif
}


TEST(spatialOrder, partnersCloserInMemoryThanRowMajor)
{
    // A dense bed, partners within one cell width: the Hilbert order
    // brings the median partner several times closer in memory than the
    // row-major cell order, and a random order is far worse than both
    // (closer is not necessarily faster: see spatialOrder.H)
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 0.5), {true, true, false}, 3);
    const double rc = 0.03;
    const auto x = randomPoints(box, 40000, 13);

    cellLinkedList cells(box, rc);
    cells.build(x.data(), x.size());
    const auto rowMajor = permuted(x, cells.order());

    spatialOrder curve(box, rc);
    const auto hilbert = permuted(x, curve.order(x.data(), x.size()));

    const double dRandom = medianPartnerDistance(box, x, rc);
    const double dRow = medianPartnerDistance(box, rowMajor, rc);
    const double dHilbert = medianPartnerDistance(box, hilbert, rc);
    EXPECT_LT(dRow, 0.1*dRandom);
    EXPECT_LT(dHilbert, 0.5*dRow)
        << "row-major " << dRow << ", Hilbert " << dHilbert;
}


TEST(spatialOrder, twoDimensional)
{
    domainBox box(vec3(0, 0, 0), vec3(1, 2, 0), {false, true, false}, 2);
    const auto x = randomPoints(box, 2000, 14);
    spatialOrder curve(box, 0.1);
    EXPECT_EQ(curve.nCellsPerAxis()[2], 1);
    const auto order = curve.order(x.data(), x.size());
    for (std::size_t i = 1; i < order.size(); ++i)
    {
        ASSERT_LE(curve.key(x[order[i - 1]]), curve.key(x[order[i]]));
    }
}


TEST(spatialOrder, permutesAParticleSetConsistently)
{
    // The use in the DEM model: the set permuted by the order, every
    // field following its id
    domainBox box(vec3(0, 0, 0), vec3(1, 1, 1), {false, false, false}, 3);
    const auto x = randomPoints(box, 5000, 15);
    particleSet s("grains", x.size());
    auto& R = s.add<double>("radius", outputAndRestart, 0.0);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        s.position()[i] = x[i];
        s.id()[i] = std::int64_t(i);
        R[i] = 1e-3*double(i);
    }
    spatialOrder curve(box, 0.05);
    s.permute(curve.order(s.position(), s.size()));
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const std::size_t id = std::size_t(s.id()[i]);
        ASSERT_EQ(s.position()[i], x[id]);
        ASSERT_EQ(R[i], 1e-3*double(id));
    }
    EXPECT_TRUE
    (
        spatialOrder::isIdentity(curve.order(s.position(), s.size()))
    );
}

// ************************************************************************* //
