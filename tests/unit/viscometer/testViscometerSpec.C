/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the viscometer description
  (viscometerSpec.H): the DIN 53019 defaults of what is missing, the
  least gap of five solids diameters, the paper's speeds, bad values
\*---------------------------------------------------------------------------*/

#include "viscometerTestTools.H"
#include "viscometerSpec.H"
#include "flowCurveSettings.H"

#include <string>

using namespace Foam::slurry::viscometer;
using slurryTest::dictionaryFromString;
using slurryTest::errorMessage;

TEST(viscometerSpec, missingGeometryTakesTheDinProportions)
{
    const viscometerSpec s =
        readViscometerSpec(dictionaryFromString("scene annulus2D;"), 0);
    EXPECT_DOUBLE_EQ(s.innerRadius, 0.01333);
    EXPECT_DOUBLE_EQ(s.outerRadius/s.innerRadius, 1.0847);
    EXPECT_DOUBLE_EQ(s.length, 3*s.innerRadius);
    EXPECT_DOUBLE_EQ(s.bottomGap, s.innerRadius);
    EXPECT_TRUE(s.radiiDefaulted && s.lengthDefaulted && s.speedsDefaulted);
    ASSERT_EQ(s.speeds.size(), 8u);
    EXPECT_DOUBLE_EQ(s.speeds.front(), 3.5);
    EXPECT_DOUBLE_EQ(s.speeds.back(), 350);
    EXPECT_EQ(s.resolution, 10);

    // Only the cup given: the bob in proportion
    const viscometerSpec c = readViscometerSpec
    (
        dictionaryFromString("scene slab3D; outerRadius 0.02; length 0.05;"), 0
    );
    EXPECT_DOUBLE_EQ(c.innerRadius, 0.02/1.0847);
    EXPECT_DOUBLE_EQ(c.length, 0.05);
    EXPECT_FALSE(c.lengthDefaulted);

    // Given values are kept
    const viscometerSpec g = readViscometerSpec
    (
        dictionaryFromString
        (
            "scene sector3D; innerRadius 0.007; outerRadius 0.0076;"
            " length 0.021; speeds (10 20); resolution 6;"
        ),
        0
    );
    EXPECT_DOUBLE_EQ(g.innerRadius, 0.007);
    EXPECT_DOUBLE_EQ(g.outerRadius, 0.0076);
    EXPECT_EQ(g.speeds.size(), 2u);
    EXPECT_EQ(g.resolution, 6);
    EXPECT_FALSE(g.radiiDefaulted || g.speedsDefaulted);
}


TEST(viscometerSpec, defaultGapHoldsFiveSolidsDiameters)
{
    // 0.5 mm grains: 5 d/(1.0847 - 1) = 29.5 mm > the CC27 bob
    const viscometerSpec s = readViscometerSpec
    (
        dictionaryFromString("scene annulus2D; solidsMassFraction 0.3;"), 5e-4
    );
    EXPECT_NEAR(s.gap(), 5*5e-4, 1e-15);
    EXPECT_NEAR(s.innerRadius, 5*5e-4/0.0847, 1e-12);
    std::cout << "    0.5 mm solids: bob " << s.innerRadius << " m, gap "
        << s.gap()/5e-4 << " diameters" << std::endl;

    // Fine grains keep the CC27 bob; without solids the diameter is moot
    EXPECT_DOUBLE_EQ
    (
        readViscometerSpec
        (
            dictionaryFromString("scene annulus2D; solidsMassFraction 0.3;"),
            1e-4
        ).innerRadius,
        0.01333
    );
    EXPECT_DOUBLE_EQ
    (
        readViscometerSpec(dictionaryFromString("scene annulus2D;"), 5e-4)
            .innerRadius,
        0.01333
    );
}


TEST(viscometerSpec, theFlowCurveSeesTheSameGeometry)
{
    const Foam::dictionary d = dictionaryFromString("outerRadius 0.02;");
    const flowCurveSettings f = readFlowCurveSettings(d);
    const viscometerSpec s = readViscometerGeometry(d, 0);
    EXPECT_DOUBLE_EQ(f.geometry.innerRadius, s.innerRadius);
    EXPECT_DOUBLE_EQ(f.geometry.outerRadius, 0.02);
    EXPECT_DOUBLE_EQ(f.geometry.length, 3*0.02/1.0847);
}


TEST(viscometerSpec, badValuesNameTheEntry)
{
    const struct { std::string text; const char* parts[3]; } cases[] =
    {
        {"innerRadius 0.01;", {"'scene'", "", ""}},
        {"scene cupAndBob; innerRadius 0.01;", {"'scene'", "annulus2D", "sector3D"}},
        {"scene annulus2D; speeds ();", {"'speeds'", "empty", "rpm"}},
        {"scene annulus2D; speeds (10 -5);", {"'speeds'", "-5", "> 0 rpm"}},
        {"scene annulus2D; innerRadius 0.02; outerRadius 0.01;", {"'outerRadius'", "'innerRadius'", "must be >"}},
        {"scene annulus2D; resolution 2;", {"'resolution'", "4", ""}},
        {"scene annulus2D; solidsMassFraction 1.2;", {"'solidsMassFraction'", "", ""}}
    };
    for (const auto& c : cases)
    {
        const std::string msg = errorMessage
        (
            [&c]() { readViscometerSpec(dictionaryFromString(c.text), 0); }
        );
        for (const char* part : c.parts)
        {
            EXPECT_HAS(msg, part) << "input: " << c.text;
        }
    }
}


// ************************************************************************* //
