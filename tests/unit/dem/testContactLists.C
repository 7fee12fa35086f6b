/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the persistent DEM contact lists: the pairs
  within the skin (against brute force, across periodic seams), contact
  histories carried by particle id over rebuilds, reorderings (the
  solver's sorting) and a reload from the state set (a restart), with the
  sign flip when the pair's order changes; wall contacts and the
  inheritance of a history by a neighbouring feature
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "pairContactList.H"
#include "wallContactList.H"

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

using namespace demTest;
using Foam::slurry::domainBox;
using Foam::slurry::cellLinkedList;
using Foam::slurry::particleSet;

namespace
{

struct cloud
{
    std::vector<vec3> x;
    std::vector<double> R;
    std::vector<std::int64_t> id;
};


cloud randomCloud(const domainBox& box, const std::size_t n, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    cloud c;
    for (std::size_t i = 0; i < n; ++i)
    {
        vec3 p;
        for (int a = 0; a < 3; ++a)
        {
            p[a] = box.min()[a] + u(gen)*box.length()[a];
        }
        c.x.push_back(p);
        c.R.push_back(0.02 + 0.01*u(gen));
        c.id.push_back(std::int64_t(1000 + 7*i));     // sparse-ish ids
    }
    return c;
}


//- Pairs (by id, smaller first) within the skin by brute force
std::map<std::pair<std::int64_t, std::int64_t>, bool> brutePairs
(
    const domainBox& box,
    const cloud& c,
    const double skin
)
{
    std::map<std::pair<std::int64_t, std::int64_t>, bool> out;
    for (std::size_t i = 0; i < c.x.size(); ++i)
    {
        for (std::size_t j = i + 1; j < c.x.size(); ++j)
        {
            const double d = box.separation(c.x[i], c.x[j]).norm();
            if (d < c.R[i] + c.R[j] + skin)
            {
                out[{std::min(c.id[i], c.id[j]), std::max(c.id[i], c.id[j])}] = true;
            }
        }
    }
    return out;
}


//- The history the test gives the pair (a, b), a < b by id, on a's side
vec3 stamp(const std::int64_t a, const std::int64_t b)
{
    return vec3(double(a), double(b), 1.0);
}

} // End anonymous namespace


TEST(demPairContacts, listsThePairsWithinTheSkinAcrossPeriodicSeams)
{
    const domainBox box(vec3::Zero(), vec3(1, 0.8, 0.6), {true, false, true}, 3);
    const cloud c = randomCloud(box, 1500, 1);
    const double skin = 0.01;
    cellLinkedList cells(box, 2*0.03 + skin);
    pairContactList list("grains.demContacts");
    list.build(cells, c.x.data(), c.R.data(), c.id.data(), c.x.size(), skin);

    const auto ref = brutePairs(box, c, skin);
    EXPECT_EQ(list.size(), ref.size());
    std::size_t missing = 0;
    for (std::size_t k = 0; k < list.size(); ++k)
    {
        const std::int64_t a = c.id[list.first()[k]];
        const std::int64_t b = c.id[list.second()[k]];
        missing += !ref.count({std::min(a, b), std::max(a, b)});
        EXPECT_LT(list.first()[k], list.second()[k]);
        if (k > 0 && list.first()[k] == list.first()[k - 1])
        {
            EXPECT_LT(list.second()[k - 1], list.second()[k]) << "row not ascending";
        }
    }
    EXPECT_EQ(missing, 0u);

    // Every pair appears once in its second partner's index, ascending
    std::size_t nSecond = 0;
    for (std::size_t p = 0; p < c.x.size(); ++p)
    {
        for (std::size_t q = list.secondBegin(p); q < list.secondEnd(p); ++q)
        {
            EXPECT_EQ(list.second()[list.secondPair(q)], p);
            if (q > list.secondBegin(p))
            {
                EXPECT_LT
                (
                    list.first()[list.secondPair(q - 1)],
                    list.first()[list.secondPair(q)]
                );
            }
            ++nSecond;
        }
    }
    EXPECT_EQ(nSecond, list.size());
}


TEST(demPairContacts, historiesSurviveRebuildsReorderingAndReload)
{
    const domainBox box(vec3::Zero(), vec3(1, 1, 1), {true, true, true}, 3);
    cloud c = randomCloud(box, 800, 2);
    const double skin = 0.01;
    cellLinkedList cells(box, 2*0.03 + skin);

    pairContactList list("grains.demContacts");
    list.build(cells, c.x.data(), c.R.data(), c.id.data(), c.x.size(), skin);
    ASSERT_TRUE(list.valid(c.id.data(), c.x.size()));

    // Give every listed pair a history on the first partner's side
    for (std::size_t k = 0; k < list.size(); ++k)
    {
        const std::int64_t a = c.id[list.first()[k]];
        const std::int64_t b = c.id[list.second()[k]];
        const double sign = a < b ? 1 : -1;
        list.tangentialOverlap()[k] = sign*stamp(std::min(a, b), std::max(a, b));
        list.rollingTorque()[k] = -sign*stamp(std::min(a, b), std::max(a, b));
    }
    const std::size_t nListed = list.size();

    auto checkCarried = [&](const pairContactList& l, const cloud& cc)
    {
        std::size_t bad = 0;
        for (std::size_t k = 0; k < l.size(); ++k)
        {
            const std::int64_t a = cc.id[l.first()[k]];
            const std::int64_t b = cc.id[l.second()[k]];
            const double sign = a < b ? 1 : -1;
            const vec3 expect = sign*stamp(std::min(a, b), std::max(a, b));
            bad += (l.tangentialOverlap()[k] != expect);
            bad += (l.rollingTorque()[k] != vec3(-expect));
        }
        return bad;
    };

    // 1. Rebuild in place
    list.build(cells, c.x.data(), c.R.data(), c.id.data(), c.x.size(), skin);
    EXPECT_EQ(list.size(), nListed);
    EXPECT_EQ(list.nCarried(), nListed);
    EXPECT_EQ(checkCarried(list, c), 0u);

    // 2. Reorder the particles (as the solver's sort does): invalid, and a
    //    rebuild carries every history with the pair's new orientation
    std::vector<std::size_t> order(c.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 gen(5);
    std::shuffle(order.begin(), order.end(), gen);
    cloud shuffled;
    for (const std::size_t o : order)
    {
        shuffled.x.push_back(c.x[o]);
        shuffled.R.push_back(c.R[o]);
        shuffled.id.push_back(c.id[o]);
    }
    EXPECT_FALSE(list.valid(shuffled.id.data(), shuffled.x.size()));
    list.build
    (
        cells, shuffled.x.data(), shuffled.R.data(), shuffled.id.data(),
        shuffled.x.size(), skin
    );
    EXPECT_EQ(list.nCarried(), nListed);
    EXPECT_EQ(checkCarried(list, shuffled), 0u);

    // 3. A restart: a fresh list loaded from the saved state
    pairContactList reloaded("grains.demContacts");
    reloaded.state() = list.state();
    EXPECT_FALSE(reloaded.valid(shuffled.id.data(), shuffled.x.size()));
    reloaded.build
    (
        cells, shuffled.x.data(), shuffled.R.data(), shuffled.id.data(),
        shuffled.x.size(), skin
    );
    EXPECT_EQ(reloaded.nCarried(), nListed);
    EXPECT_EQ(checkCarried(reloaded, shuffled), 0u);

    // The saved state holds the restart fields only
    std::vector<std::string> saved;
    for (const auto& f : list.state().fields())
    {
        if (f->isRestart())
        {
            saved.push_back(f->name());
        }
    }
    EXPECT_EQ
    (
        saved,
        (std::vector<std::string>{"idI", "idJ", "tangentialOverlap", "rollingTorque"})
    );
}


TEST(demWallContacts, historyByFeatureAndInheritedAcrossFeatures)
{
    wallContactList list("grains.demWallContacts");

    // Step 1: particle 0 touches wall 0 (feature 3) and wall 1; particle 2
    // touches wall 0 (feature 5)
    std::vector<std::vector<wallContactRecord>> buffers(2);
    auto rec = [](std::uint32_t p, int w, std::int64_t f, vec3 n, double s)
    {
        wallContactRecord r;
        r.particle = p;
        r.wall = w;
        r.feature = f;
        r.normal = n;
        r.tangentialOverlap = vec3(s, 0, 0);
        r.rollingTorque = vec3(0, s, 0);
        return r;
    };
    buffers[0].push_back(rec(0, 0, 3, vec3::UnitZ(), 1));
    buffers[0].push_back(rec(0, 1, 0, vec3::UnitX(), 2));
    buffers[1].push_back(rec(2, 0, 5, vec3::UnitZ(), 3));
    const std::int64_t id[] = {10, 11, 12};
    list.assign(buffers, id, 3);
    ASSERT_EQ(list.size(), 3u);
    EXPECT_EQ(list.begin(0), 0u);
    EXPECT_EQ(list.end(0), 2u);
    EXPECT_EQ(list.begin(1), list.end(1));

    // Step 2: particle 0 now touches wall 0 through feature 4 (its contact
    // rolled onto the next facet, normal a little turned) and wall 1 as
    // before; particle 2 touches wall 0 through feature 5 and a new one
    // whose normal is far from every old contact
    wallContactRecord p0[2] =
    {
        rec(0, 0, 4, vec3(0.1, 0, 1).normalized(), 0),
        rec(0, 1, 0, vec3::UnitX(), 0)
    };
    list.inherit(0, p0, 2);
    EXPECT_EQ(p0[0].tangentialOverlap, vec3(1, 0, 0));   // inherited
    EXPECT_EQ(p0[1].tangentialOverlap, vec3(2, 0, 0));   // same feature
    EXPECT_EQ(p0[0].particle, 0u);

    wallContactRecord p2[2] =
    {
        rec(2, 0, 5, vec3::UnitZ(), 0),
        rec(2, 0, 9, vec3::UnitY(), 0)
    };
    list.inherit(2, p2, 2);
    EXPECT_EQ(p2[0].tangentialOverlap, vec3(3, 0, 0));
    EXPECT_EQ(p2[1].tangentialOverlap, vec3::Zero());    // a new contact

    // A reordering (ids kept) and a reload: index() by id
    wallContactList reloaded("grains.demWallContacts");
    reloaded.state() = list.state();
    const std::int64_t newOrder[] = {12, 10, 11};
    reloaded.index(newOrder, 3, 2);
    ASSERT_TRUE(reloaded.indexed());
    EXPECT_EQ(reloaded.end(0) - reloaded.begin(0), 1u);     // id 12
    EXPECT_EQ(reloaded.end(1) - reloaded.begin(1), 2u);     // id 10
    EXPECT_EQ(reloaded.tangentialOverlap()[reloaded.begin(0)], vec3(3, 0, 0));
    EXPECT_EQ(reloaded.wall()[reloaded.begin(1) + 1], 1);
}


// ************************************************************************* //
