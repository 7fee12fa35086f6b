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


TEST(particleSet, permutationMovesEveryRegisteredFieldWithItsId)
{
    // Fields of every kind and flag, as a DEM set carries them (scratch
    // fields included: a reordering must not leave any behind)
    const std::size_t n = 1000;
    particleSet s("grains", n);
    auto& R = s.add<double>("radius", outputAndRestart, 0.0);
    auto& mat = s.add<std::int64_t>("material", outputAndRestart, -1);
    auto& w = s.add<vec3>("angularVelocity", outputAndRestart, vec3::Zero());
    auto& F = s.add<vec3>("force", restart, vec3::Zero());
    auto& beta = s.add<double>("dragCoefficient", noFlags, 0.0);
    auto& out = s.add<vec3>("fluidForce", output, vec3::Zero());

    // Every value a function of the particle's id (ids 7, 10, 13, ...)
    auto value = [](std::int64_t id, int field)
    {
        return 1000.0*field + 0.5*double(id);
    };
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::int64_t id = 7 + 3*std::int64_t(i);
        s.id()[i] = id;
        s.position()[i] = vec3(value(id, 1), value(id, 2), value(id, 3));
        s.velocity()[i] = vec3(value(id, 4), 0, 0);
        R[i] = value(id, 5);
        mat[i] = 2*id;
        w[i] = vec3(0, value(id, 6), 0);
        F[i] = vec3(0, 0, value(id, 7));
        beta[i] = value(id, 8);
        out[i] = vec3::Constant(value(id, 9));
    }

    // A pseudo-random bijection
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        order[i] = (i*389 + 17) % n;
    }
    const std::vector<std::int64_t> oldIds(s.id(), s.id() + n);
    s.permute(order);

    ASSERT_EQ(s.size(), n);
    std::vector<bool> seen(n, false);
    for (std::size_t i = 0; i < n; ++i)
    {
        // The particle now at i is the one that was at order[i] ...
        const std::int64_t id = s.id()[i];
        ASSERT_EQ(id, oldIds[order[i]]);
        ASSERT_FALSE(seen[order[i]]) << "particle duplicated";
        seen[order[i]] = true;

        // ... and every field moved with it (the references stay valid)
        EXPECT_EQ(s.position()[i], vec3(value(id, 1), value(id, 2), value(id, 3)));
        EXPECT_EQ(s.velocity()[i][0], value(id, 4));
        EXPECT_EQ(R[i], value(id, 5));
        EXPECT_EQ(mat[i], 2*id);
        EXPECT_EQ(w[i][1], value(id, 6));
        EXPECT_EQ(F[i][2], value(id, 7));
        EXPECT_EQ(beta[i], value(id, 8));
        EXPECT_EQ(out[i], vec3::Constant(value(id, 9)));
    }
    for (const auto& f : s.fields())
    {
        EXPECT_EQ(f->size(), n) << f->name();
    }

    // The inverse permutation restores the original order exactly
    std::vector<std::size_t> inverse(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        inverse[order[i]] = i;
    }
    s.permute(inverse);
    for (std::size_t i = 0; i < n; ++i)
    {
        ASSERT_EQ(s.id()[i], oldIds[i]);
        EXPECT_EQ(R[i], value(oldIds[i], 5));
    }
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
