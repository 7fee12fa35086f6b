/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the DEM contacts across the seams of a
  rotationally periodic sector (sectorImages, pairContactList with
  turns): a contact across a seam is listed once, as the particle and the
  image of positive turn; when a particle wraps into the sector the
  contact is re-keyed, its history turned with the first partner (or
  handed to the other view, negated and turned back), and the next build
  carries it
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "pairContactList.H"
#include "sectorImages.H"

using namespace demTest;
using Foam::slurry::domainBox;
using Foam::slurry::cellLinkedList;
using Foam::slurry::sectorPeriodicity;
using Foam::slurry::sectorImages;
using Foam::slurry::granular::canonicalTurn;

namespace
{

const double deg = 3.14159265358979323846/180;

//- A point at radius 1 and angle theta [deg] about z
vec3 at(const double thetaDeg)
{
    return vec3(std::cos(thetaDeg*deg), std::sin(thetaDeg*deg), 0);
}

//- Two spheres of radius 0.01 in a sector of 45 degrees (8 round z)
struct twoSpheres
{
    sectorPeriodicity sector{vec3::Zero(), 2, 45};
    domainBox box{vec3(-1.5, -1.5, -0.1), vec3(1.5, 1.5, 0.1), {false, false, false}, 3};
    cellLinkedList cells{box, 0.05};
    sectorImages images{&sector, sectorImages::turnSelection::positive};
    std::vector<double> imageR;
    pairContactList list{"grains.demContacts"};
    std::vector<vec3> x;
    std::vector<double> R{0.01, 0.01};
    std::vector<std::int64_t> id{10, 20};

    twoSpheres(const double theta0, const double theta1)
    :
        x{at(theta0), at(theta1)}
    {
        list.enableTurns();
    }

    void build()
    {
        images.choose(x.data(), 2, 0.03);
        images.copy(R.data(), imageR);
        list.build
        (
            cells, images.x(), imageR.data(), id.data(), 2, 0.01,
            pairContactList::imageSet(images)
        );
    }

    //- Move particle p to theta and wrap it: its turn
    int moveAndWrap(const std::size_t p, const double theta)
    {
        x[p] = at(theta);
        return sector.wrap(x[p]);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

TEST(demSectorContacts, canonicalTurns)
{
    EXPECT_EQ(canonicalTurn(-7, 8), 1);
    EXPECT_EQ(canonicalTurn(7, 8), -1);
    EXPECT_EQ(canonicalTurn(4, 8), 4);
    EXPECT_EQ(canonicalTurn(-4, 8), 4);
    EXPECT_EQ(canonicalTurn(8, 8), 0);
    EXPECT_EQ(canonicalTurn(2, 4), 2);
    EXPECT_EQ(canonicalTurn(-3, 4), 1);
}


// Spheres at 44.9 and 0.1 degrees touch across the seam: one pair, the
// first sphere with the image of the second turned by +1
TEST(demSectorContacts, aContactAcrossTheSeamIsListedOnce)
{
    twoSpheres s(44.9, 0.1);
    s.build();
    ASSERT_EQ(s.list.size(), 1u);
    EXPECT_EQ(s.list.first()[0], 0u);
    const std::uint32_t g = s.list.second()[0];
    ASSERT_GE(g, 2u);
    EXPECT_EQ(s.images.source(g - 2), 1u);
    EXPECT_EQ(s.images.turnOf(g - 2), 1);
    EXPECT_EQ(s.list.state().get<std::int64_t>("idI")[0], 10);
    EXPECT_EQ(s.list.state().get<std::int64_t>("idJ")[0], 20);
    EXPECT_EQ(s.list.turn()[0], 1);
    EXPECT_LT((s.images.x()[g] - s.x[0]).norm(), 0.0035);
}


// The first sphere crosses the seam (wraps by -1): the contact becomes a
// direct one and its history, on the first sphere's side, turns with it
TEST(demSectorContacts, historyTurnsWithTheFirstPartner)
{
    twoSpheres s(44.9, 0.1);
    s.build();
    const vec3 S(1e-6, 2e-6, 3e-7), M(-4e-9, 5e-9, 6e-9);
    s.list.tangentialOverlap()[0] = S;
    s.list.rollingTorque()[0] = M;

    const int w0 = s.moveAndWrap(0, 45.05);
    EXPECT_EQ(w0, -1);
    const std::vector<int> wrapped{w0, 0};
    s.list.turnHistories(s.id.data(), 2, wrapped.data(), 8, s.images.turns());
    s.build();
    ASSERT_EQ(s.list.size(), 1u);
    EXPECT_EQ(s.list.second()[0], 1u);        // direct now
    EXPECT_EQ(s.list.nCarried(), 1u);
    const Eigen::Matrix3d T = s.sector.turn(-1);
    EXPECT_LT((s.list.tangentialOverlap()[0] - T*S).norm(), 1e-20);
    EXPECT_LT((s.list.rollingTorque()[0] - T*M).norm(), 1e-22);
}


// A direct contact whose second sphere crosses the seam (wraps by +1,
// reported as -7): the other view, the second sphere with the first's
// image, takes the history negated and turned into its frame
TEST(demSectorContacts, historyGoesToTheOtherViewWhenTheSecondWraps)
{
    twoSpheres s(0.05, 0.2);
    s.build();
    ASSERT_EQ(s.list.size(), 1u);
    EXPECT_EQ(s.list.second()[0], 1u);
    const vec3 S(1e-6, -2e-6, 3e-7), M(4e-9, 5e-9, -6e-9);
    s.list.tangentialOverlap()[0] = S;
    s.list.rollingTorque()[0] = M;

    const int w1 = s.moveAndWrap(1, -0.05);
    EXPECT_EQ(canonicalTurn(w1, 8), 1);
    const std::vector<int> wrapped{0, w1};
    s.list.turnHistories(s.id.data(), 2, wrapped.data(), 8, s.images.turns());
    EXPECT_EQ(s.list.state().get<std::int64_t>("idI")[0], 20);
    EXPECT_EQ(s.list.turn()[0], 1);

    s.build();
    ASSERT_EQ(s.list.size(), 1u);
    EXPECT_EQ(s.list.first()[0], 1u);
    EXPECT_EQ(s.list.nCarried(), 1u);
    const Eigen::Matrix3d T = s.sector.turn(1);
    EXPECT_LT((s.list.tangentialOverlap()[0] + T*S).norm(), 1e-20);
    EXPECT_LT((s.list.rollingTorque()[0] + T*M).norm(), 1e-22);
}


// ************************************************************************* //
