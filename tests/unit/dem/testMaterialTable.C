/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the DEM material and interaction table: the
  Usage example of materialTable.H, the pair table, and bad input stopping
  with a message that names the entry
\*---------------------------------------------------------------------------*/

#include "slurryTestTools.H"
#include "demTestTools.H"
#include "materialTable.H"
#include "restitutionCalibration.H"
#include "OStringStream.H"

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace Foam;
using namespace Foam::slurry::granular;
using demTest::relErr;

namespace
{

// A copy of the Usage example of materialTable.H (the test
// usageExampleOfHeaderParses reads the header itself when SLURRY_SRC is
// set, so the two cannot drift apart unnoticed)
const char* usageExample = R"(
        normalModel      hertz;         // hertz
        tangentialModel  mindlin;       // mindlin | none
        dampingModel     viscoelastic;  // viscoelastic | none
        rollingModel     epsd;          // epsd | constantTorque | none
        allowAttraction  false;         // optional, default false
        calibrateRestitution yes;       // optional, default no

        materials
        {
            quartz { density 2800; youngsModulus 1e7; poissonsRatio 0.3; }
            steel  { youngsModulus 2e11; poissonsRatio 0.3; }  // a wall
            glass  { density 2500; youngsModulus 6e10; poissonsRatio 0.23; }
            plate  { rigid true; }                             // a wall
        }

        interactions
        (
            default
            {
                restitution 0.3; friction 0.5; rollingFriction 0.1;
            }
            (quartz steel)
            {
                restitution 0.3; friction 0.3; rollingFriction 0.1;
            }
            (glass glass)
            {
                restitution 0.9; friction 0.1; rollingFriction 0.01;
            }
        );
)";


//- The first verbatim block after 'Usage' in a header
std::string usageBlock(const std::string& file)
{
    std::ifstream is(file);
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string text = ss.str();
    const auto u = text.find("\nUsage");
    if (u == std::string::npos)
    {
        return std::string();
    }
    const auto b = text.find("\\verbatim", u);
    const auto e = text.find("\\endverbatim", b);
    if (b == std::string::npos || e == std::string::npos)
    {
        return std::string();
    }
    const auto start = b + std::string("\\verbatim").size();
    return text.substr(start, e - start);
}


std::string replaced
(
    const std::string& text,
    const std::string& from,
    const std::string& to
)
{
    std::string s = text;
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << "test set-up: no '" << from << "'";
    if (p != std::string::npos)
    {
        s.replace(p, from.size(), to);
    }
    return s;
}


std::string tableError(const std::string& text)
{
    return slurryTest::errorMessage
    (
        [&]
        {
            const dictionary d = slurryTest::dictionaryFromString(text);
            materialTable t(d);
        }
    );
}


void checkUsageTable(const materialTable& t)
{
    ASSERT_EQ(t.size(), 4);
    const label quartz = t.index("quartz");
    const label steel = t.index("steel");
    const label glass = t.index("glass");
    const label plate = t.index("plate");
    EXPECT_EQ(quartz, 0);
    EXPECT_EQ(plate, 3);

    EXPECT_TRUE(t.law().normal == normalModel::hertz);
    EXPECT_TRUE(t.law().tangential == tangentialModel::mindlin);
    EXPECT_TRUE(t.law().damping == dampingModel::viscoelastic);
    EXPECT_TRUE(t.law().rolling == rollingModel::epsd);
    EXPECT_FALSE(t.law().allowAttraction);

    EXPECT_TRUE(t.hasDensity(quartz));
    EXPECT_FALSE(t.hasDensity(steel));
    EXPECT_DOUBLE_EQ(t.material(glass).density, 2500);
    EXPECT_TRUE(std::isinf(t.material(plate).youngsModulus));

    // Own pair entry, in both orders
    for (const auto& p : {std::make_pair(quartz, steel),
                          std::make_pair(steel, quartz)})
    {
        const pairCoeffs& c = t.pair(p.first, p.second);
        EXPECT_DOUBLE_EQ(c.friction, 0.3);
        EXPECT_DOUBLE_EQ(c.restitution, 0.3);
        EXPECT_DOUBLE_EQ(c.rollingFriction, 0.1);
        // (the attractive force clipped: beta calibrated to return 0.3)
        EXPECT_DOUBLE_EQ(c.beta, clippedDampingBeta(0.3));
        const double Ystar = 1/(0.91/1e7 + 0.91/2e11);
        const double Gstar =
            1/(2*1.7*1.3/1e7 + 2*1.7*1.3/2e11);
        EXPECT_LT(relErr(c.Ystar, Ystar), 1e-14);
        EXPECT_LT(relErr(c.Gstar, Gstar), 1e-14);
    }

    // Default
    EXPECT_DOUBLE_EQ(t.pair(quartz, quartz).friction, 0.5);
    EXPECT_DOUBLE_EQ(t.pair(glass, quartz).friction, 0.5);
    EXPECT_TRUE(t.hasInteraction(steel, plate));

    // Own entry of a like pair
    EXPECT_DOUBLE_EQ(t.pair(glass, glass).restitution, 0.9);
    EXPECT_DOUBLE_EQ(t.pair(glass, glass).rollingFriction, 0.01);

    // Rigid partner: Y* of quartz alone
    EXPECT_LT(relErr(t.pair(quartz, plate).Ystar, 1e7/0.91), 1e-14);

    // Flat table, row-major
    EXPECT_EQ(&t.pairTable()[glass*t.size() + quartz], &t.pair(glass, quartz));

    // Time scales
    const double R = 2e-4;
    const double G = 1e7/2.6;
    const double tR =
        demPi*R*std::sqrt(2800/G)/(0.1631*0.3 + 0.8766);
    EXPECT_LT(relErr(t.rayleighTimeStep(quartz, R), tR), 1e-14);
    const double m = 4.0/3.0*demPi*R*R*R*2800;
    const double tc = t.contactTime(quartz, R, m, steel, rigid, rigid, 1.0);
    EXPECT_LT
    (
        relErr(tc, hertzContactTime(m, R, t.pair(quartz, steel).Ystar, 1.0)),
        1e-14
    );

    OStringStream os;
    t.writeInfo(os);
    EXPECT_NE(os.str().find("(quartz steel)"), std::string::npos) << os.str();
}

} // End anonymous namespace


TEST(demMaterialTable, usageExampleParses)
{
    const dictionary d = slurryTest::dictionaryFromString(usageExample);
    const materialTable t(d);
    checkUsageTable(t);
}


TEST(demMaterialTable, usageExampleOfHeaderParses)
{
    const char* src = std::getenv("SLURRY_SRC");
    if (!src)
    {
        GTEST_SKIP() << "SLURRY_SRC not set (source etc/bashrc)";
    }
    const std::string file =
        std::string(src) + "/dem/materials/materialTable.H";
    std::string block = usageBlock(file);
    ASSERT_FALSE(block.empty()) << "no Usage example in " << file;
    EXPECT_EQ(block, std::string(usageExample) + "    ")
        << "the Usage example of materialTable.H and the copy in this test"
        << " differ";
    const dictionary d = slurryTest::dictionaryFromString(block);
    const materialTable t(d);
    checkUsageTable(t);
}


TEST(demMaterialTable, modelsCanBeSwitchedOff)
{
    std::string text = replaced(usageExample, "mindlin;  ", "none;  ");
    text = replaced(text, "viscoelastic;  ", "none;  ");
    text = replaced
    (
        text, "rollingModel     epsd;", "rollingModel constantTorque;"
    );
    text = replaced(text, "allowAttraction  false;", "allowAttraction true;");
    const dictionary d = slurryTest::dictionaryFromString(text);
    const materialTable t(d);
    EXPECT_TRUE(t.law().tangential == tangentialModel::none);
    EXPECT_TRUE(t.law().damping == dampingModel::none);
    EXPECT_TRUE(t.law().rolling == rollingModel::constantTorque);
    EXPECT_TRUE(t.law().allowAttraction);
    // Without damping every contact is elastic, without tangential model
    // frictionless
    EXPECT_DOUBLE_EQ(t.pair(0, 1).restitution, 1);
    EXPECT_DOUBLE_EQ(t.pair(0, 1).beta, 0);
    EXPECT_DOUBLE_EQ(t.pair(0, 1).friction, 0);
    EXPECT_DOUBLE_EQ(t.pair(0, 1).rollingFriction, 0.1);
}


TEST(demMaterialTable, badRestitutionNamesEntryAndPair)
{
    for (const char* bad : {"restitution 0;", "restitution -0.2;",
                            "restitution 1.2;"})
    {
        const std::string msg = tableError
        (
            replaced
            (
                usageExample,
                "restitution 0.3; friction 0.3;",
                std::string(bad) + " friction 0.3;"
            )
        );
        EXPECT_NE(msg.find("'restitution'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("quartz"), std::string::npos) << msg;
        EXPECT_NE(msg.find("steel"), std::string::npos) << msg;
        EXPECT_NE(msg.find("restitution [-] must be"), std::string::npos)
            << msg;
    }
}


TEST(demMaterialTable, negativeFrictionNamesEntry)
{
    std::string msg = tableError
    (
        replaced(usageExample, "friction 0.5;", "friction -0.5;")
    );
    EXPECT_NE(msg.find("'friction'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("default"), std::string::npos) << msg;
    EXPECT_NE(msg.find(">= 0"), std::string::npos) << msg;

    msg = tableError
    (
        replaced(usageExample, "rollingFriction 0.01;", "rollingFriction -1;")
    );
    EXPECT_NE(msg.find("'rollingFriction'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("glass"), std::string::npos) << msg;
}


TEST(demMaterialTable, unknownMaterialInPairIsNamed)
{
    const std::string msg = tableError
    (
        replaced(usageExample, "(quartz steel)", "(quartz granite)")
    );
    EXPECT_NE(msg.find("'granite'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("quartz"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Valid materials"), std::string::npos) << msg;
}


TEST(demMaterialTable, unknownModelKeywordListsValidOnes)
{
    std::string msg = tableError
    (
        replaced(usageExample, "rollingModel     epsd;", "rollingModel epsd2;")
    );
    EXPECT_NE(msg.find("rollingModel"), std::string::npos) << msg;
    EXPECT_NE(msg.find("epsd2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("constantTorque"), std::string::npos) << msg;

    msg = tableError
    (
        replaced(usageExample, "normalModel      hertz;", "normalModel hooke;")
    );
    EXPECT_NE(msg.find("normalModel"), std::string::npos) << msg;
    EXPECT_NE(msg.find("hooke"), std::string::npos) << msg;
    EXPECT_NE(msg.find("hertz"), std::string::npos) << msg;

    msg = tableError
    (
        replaced(usageExample, "dampingModel     viscoelastic;",
                 "dampingModel tsuji;")
    );
    EXPECT_NE(msg.find("dampingModel"), std::string::npos) << msg;
    EXPECT_NE(msg.find("viscoelastic"), std::string::npos) << msg;
}


TEST(demMaterialTable, missingPairWithoutDefaultNamesBoth)
{
    std::string text = usageExample;
    const auto b = text.find("            default");
    const auto e = text.find("            (quartz steel)");
    text.erase(b, e - b);
    const std::string msg = tableError(text);
    // quartz-quartz is the first pair without an entry
    EXPECT_NE(msg.find("(quartz quartz)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no default"), std::string::npos) << msg;

    // With only the quartz-glass pair missing, both are named
    text = replaced
    (
        text,
        "            (glass glass)",
        "            (quartz quartz) { restitution 0.5; friction 0.5;"
        " rollingFriction 0.1; }\n"
        "            (quartz plate) { restitution 0.5; friction 0.5;"
        " rollingFriction 0.1; }\n"
        "            (glass steel) { restitution 0.5; friction 0.5;"
        " rollingFriction 0.1; }\n"
        "            (glass plate) { restitution 0.5; friction 0.5;"
        " rollingFriction 0.1; }\n"
        "            (glass glass)"
    );
    const std::string msg2 = tableError(text);
    EXPECT_NE(msg2.find("(quartz glass)"), std::string::npos) << msg2;

    // All pairs that can touch given: steel-plate (two walls) needs none
    text = replaced
    (
        text,
        "            (glass glass)",
        "            (glass quartz) { restitution 0.5; friction 0.5;"
        " rollingFriction 0.1; }\n"
        "            (glass glass)"
    );
    const dictionary d = slurryTest::dictionaryFromString(text);
    const materialTable t(d);
    EXPECT_FALSE(t.hasInteraction(t.index("steel"), t.index("plate")));
    EXPECT_TRUE(t.hasInteraction(t.index("glass"), t.index("quartz")));
}


TEST(demMaterialTable, otherBadInputStops)
{
    // Typo in a material
    std::string msg = tableError
    (
        replaced(usageExample, "density 2800;", "densty 2800;")
    );
    EXPECT_NE(msg.find("'densty'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("youngsModulus"), std::string::npos) << msg;

    // Typo in an interaction
    msg = tableError
    (
        replaced(usageExample, "friction 0.1;", "fricton 0.1;")
    );
    EXPECT_NE(msg.find("'fricton'"), std::string::npos) << msg;

    // Missing friction with a tangential model on
    msg = tableError
    (
        replaced(usageExample, "friction 0.1;", "")
    );
    EXPECT_NE(msg.find("'friction'"), std::string::npos) << msg;

    // Poisson's ratio out of range
    msg = tableError
    (
        replaced(usageExample, "poissonsRatio 0.23;", "poissonsRatio 0.6;")
    );
    EXPECT_NE(msg.find("'poissonsRatio'"), std::string::npos) << msg;

    // Rigid with moduli
    msg = tableError
    (
        replaced(usageExample, "rigid true;", "rigid true; youngsModulus 1;")
    );
    EXPECT_NE(msg.find("'youngsModulus'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rigid"), std::string::npos) << msg;

    // The same pair twice, in the other order
    msg = tableError
    (
        replaced(usageExample, "(glass glass)", "(steel quartz)")
    );
    EXPECT_NE(msg.find("twice"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(quartz steel)"), std::string::npos) << msg;

    // interactions written as a dictionary
    {
        std::string text = usageExample;
        text.erase(text.find("        interactions"));
        text +=
            "        interactions { default { restitution 0.3;"
            " friction 0.5; rollingFriction 0.1; } }\n";
        msg = tableError(text);
        EXPECT_NE(msg.find("'interactions'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("must be a list"), std::string::npos) << msg;
    }

    // Missing brace after a pair
    msg = tableError
    (
        replaced(usageExample, "(glass glass)\n            {",
                 "(glass glass)\n            restitution 0.9; {")
    );
    EXPECT_NE(msg.find("Expected '{'"), std::string::npos) << msg;

    // Unknown material by name
    const dictionary d = slurryTest::dictionaryFromString(usageExample);
    const materialTable t(d);
    msg = slurryTest::errorMessage([&]{ t.index("granite"); });
    EXPECT_NE(msg.find("'granite'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("quartz"), std::string::npos) << msg;

    // No Rayleigh step for a wall material
    msg = slurryTest::errorMessage
    (
        [&]{ t.rayleighTimeStep(t.index("steel"), 0.01); }
    );
    EXPECT_NE(msg.find("'steel'"), std::string::npos) << msg;
}


// ************************************************************************* //
