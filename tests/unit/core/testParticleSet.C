/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the particle-field registry
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "particleSet.H"

using namespace Foam::slurry;

TEST(particleSet, hasStandardFields)
{
    particleSet s("fluid", 4);
    EXPECT_EQ(s.size(), 4u);
    EXPECT_TRUE(s.found("position"));
    EXPECT_TRUE(s.found("velocity"));
    EXPECT_TRUE(s.found("id"));
    EXPECT_EQ(s.get<vec3>("position").size(), 4u);
    EXPECT_EQ(s.id()[3], -1);
}


TEST(particleSet, addIsIdempotentAndTypeChecked)
{
    particleSet s("solids", 3);
    auto& r = s.add<double>("radius", outputAndRestart, 2e-4);
    EXPECT_DOUBLE_EQ(r[2], 2e-4);
    auto& again = s.add<double>("radius", output);
    EXPECT_EQ(&r, &again);
    EXPECT_THROW(s.add<vec3>("radius"), std::out_of_range);
    EXPECT_THROW(s.get<double>("nonexistent"), std::out_of_range);
    EXPECT_THROW(s.get<std::int64_t>("radius"), std::out_of_range);
}


TEST(particleSet, resizeUsesInitialValue)
{
    particleSet s("fluid", 2);
    s.add<double>("density", outputAndRestart, 1000.0);
    s.get<double>("density")[0] = 1.0;
    s.resize(5);
    EXPECT_DOUBLE_EQ(s.get<double>("density")[0], 1.0);
    EXPECT_DOUBLE_EQ(s.get<double>("density")[4], 1000.0);
    EXPECT_EQ(s.get<vec3>("velocity").size(), 5u);
}


TEST(particleSet, permuteMovesEveryField)
{
    particleSet s("fluid", 4);
    auto& rho = s.add<double>("density");
    auto& tag = s.add<std::int64_t>("type");
    for (std::size_t i = 0; i < 4; ++i)
    {
        s.position()[i] = vec3(i, 2.0*i, 3.0*i);
        s.id()[i] = 10 + i;
        rho[i] = 100.0*i;
        tag[i] = 7*i;
    }
    s.permute({3, 1, 0, 2});
    EXPECT_EQ(s.id()[0], 13);
    EXPECT_EQ(s.id()[3], 12);
    EXPECT_DOUBLE_EQ(s.get<double>("density")[0], 300.0);
    EXPECT_EQ(s.get<std::int64_t>("type")[2], 0);
    EXPECT_DOUBLE_EQ(s.position()[1][1], 2.0);

    // Shrinking permutation drops particles
    s.permute({1, 2});
    EXPECT_EQ(s.size(), 2u);
    EXPECT_EQ(s.id()[0], 11);
    EXPECT_THROW(s.permute({5}), std::out_of_range);
}


TEST(particleSet, copyIsDeepAndAssignmentReusesStorage)
{
    particleSet a("fluid", 3);
    a.add<double>("pressure")[1] = 5.0;
    particleSet b(a);
    b.get<double>("pressure")[1] = 6.0;
    EXPECT_DOUBLE_EQ(a.get<double>("pressure")[1], 5.0);

    const double* storage = b.get<double>("pressure").begin();
    b = a;
    EXPECT_DOUBLE_EQ(b.get<double>("pressure")[1], 5.0);
    EXPECT_EQ(storage, b.get<double>("pressure").begin());
}


TEST(particleSet, runtimeLayoutAdd)
{
    particleSet s("x", 2);
    EXPECT_EQ(s.add("a", fieldKind::real, 3, restart).nComponents(), 3);
    EXPECT_EQ(s.add("b", fieldKind::integer, 1, restart).kind(),
              fieldKind::integer);
    EXPECT_THROW(s.add("c", fieldKind::real, 9, restart),
                 std::invalid_argument);
    EXPECT_THROW(s.remove("position"), std::invalid_argument);
    s.remove("a");
    EXPECT_FALSE(s.found("a"));
}

// ************************************************************************* //
