/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of a DEM cylinder wall closed by flat ends
  (demWall with 'extent'): a bob with its end face seen from outside (the
  nearest of side, end face and rim edge, against the exact distance of
  the closed cylinder) and a cup with its bottom seen from inside (side
  and bottom both touched in the corner)
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "slurryTestTools.H"
#include "demWall.H"
#include "Time.H"
#include "OSspecific.H"

#include <fstream>
#include <random>

using namespace demTest;

namespace
{

const char* materials = R"(
    normalModel hertz; tangentialModel mindlin; dampingModel viscoelastic;
    rollingModel none;
    materials { quartz { density 2650; youngsModulus 1e7; poissonsRatio 0.3; }
                steel  { youngsModulus 2e11; poissonsRatio 0.3; } }
    interactions ( default { restitution 0.5; friction 0.5; } );
)";

//- A Time on a scratch case (the walls' constructor takes one)
struct scratchCase
{
    Foam::fileName dir;
    std::unique_ptr<Foam::Time> runTime;

    scratchCase()
    :
        dir(slurryTest::scratchDir("closedCylinder"))
    {
        Foam::mkDir(dir/"system");
        std::ofstream(dir/"system"/"controlDict")
            << "FoamFile { version 2.0; format ascii; class dictionary;"
               " object controlDict; }\n"
               "application sphDemFoam; startFrom startTime; startTime 0;\n"
               "stopAt endTime; endTime 1; deltaT 1; writeControl timeStep;\n"
               "writeInterval 1;\n";
        runTime.reset
        (
            new Foam::Time
            (
                Foam::Time::controlDictName, dir.path(), dir.name(),
                "system", "constant", false, false
            )
        );
    }
};

std::unique_ptr<demWall> makeWall(const scratchCase& c, const std::string& text)
{
    static const materialTable table(slurryTest::dictionaryFromString(materials));
    static const Foam::slurry::domainBox box
    (
        vec3(-0.02, -0.02, -0.02), vec3(0.02, 0.02, 0.05), {false, false, false}, 3
    );
    return std::unique_ptr<demWall>
    (
        new demWall("w", slurryTest::dictionaryFromString(text), box, table, *c.runTime)
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

// A bob of radius 7 mm from z = 0 up: random centres round its end; the
// contact is the nearest feature, at the exact distance of the closed
// cylinder, its point on the surface and its normal pointing at the centre
TEST(demClosedCylinder, bobWithItsEndFaceFromOutside)
{
    scratchCase c;
    const auto W = makeWall
    (
        c,
        "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.007;"
        " particleSide outside; extent (0 0.04); material steel;"
    );
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const double Rc = 0.007, R = 0.5e-3;
    int counts[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < 20000; ++k)
    {
        const vec3 x(0.0085*u(gen), 0.0085*u(gen), 0.0015*u(gen));
        const double r = std::hypot(x[0], x[1]);
        // The exact distance from the solid (outside points)
        const double dr = r - Rc, dz = -x[2];
        const double exact =
            (dz > 0 && dr > 0) ? std::hypot(dr, dz)
          : (dz > 0) ? dz
          : (dr > 0) ? dr : std::max(dr, dz);
        surfaceContact m[3];
        const int n = W->contacts(x, R, m);
        if (!(exact < R))
        {
            EXPECT_EQ(n, 0);
            continue;
        }
        ASSERT_EQ(n, 1);
        ++counts[m[0].feature];
        EXPECT_NEAR(m[0].distance, exact, 1e-15);
        EXPECT_NEAR(m[0].normal.norm(), 1, 1e-14);
        EXPECT_LT((m[0].point + m[0].distance*m[0].normal - x).norm(), 1e-15);
        if (exact > 0)
        {
            // The point is on the surface: no distance from the solid
            const vec3& p = m[0].point;
            const double pr = std::hypot(p[0], p[1]);
            EXPECT_LT(std::max(pr - Rc, -p[2]), 1e-15);
            EXPECT_TRUE(pr <= Rc + 1e-15 && p[2] >= -1e-15);
        }
        EXPECT_NEAR(W->distance(x), exact, 1e-15);
    }
    // Every feature seen: side, lower end face, lower rim edge
    EXPECT_GT(counts[0], 100);
    EXPECT_GT(counts[1], 100);
    EXPECT_GT(counts[3], 100);
}


// A cup of radius 8 mm with its bottom at z = -2 mm: a sphere in the corner
// touches the side and the bottom, one near the middle the bottom only
TEST(demClosedCylinder, cupWithItsBottomFromInside)
{
    scratchCase c;
    const auto W = makeWall
    (
        c,
        "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.008;"
        " particleSide inside; extent (-0.002 1); material steel;"
    );
    const double R = 0.5e-3;
    surfaceContact m[3];
    {
        const vec3 x(0.0078, 0, -0.0018);
        ASSERT_EQ(W->contacts(x, R, m), 2);
        EXPECT_EQ(m[0].feature, 0);
        EXPECT_NEAR(m[0].distance, 0.0002, 1e-15);
        EXPECT_LT((m[0].normal - vec3(-1, 0, 0)).norm(), 1e-15);
        EXPECT_EQ(m[1].feature, 1);
        EXPECT_NEAR(m[1].distance, 0.0002, 1e-15);
        EXPECT_LT((m[1].normal - vec3(0, 0, 1)).norm(), 1e-15);
        EXPECT_LT((m[1].point - vec3(0.0078, 0, -0.002)).norm(), 1e-15);
    }
    {
        const vec3 x(0.001, 0.002, -0.0016);
        ASSERT_EQ(W->contacts(x, R, m), 1);
        EXPECT_EQ(m[0].feature, 1);
        EXPECT_NEAR(m[0].distance, 0.0004, 1e-15);
    }
    EXPECT_EQ(W->contacts(vec3(0.001, 0, 0.001), R, m), 0);
}


// ************************************************************************* //
