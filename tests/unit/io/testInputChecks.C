/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the dictionary input checks
\*---------------------------------------------------------------------------*/

#include "slurryTestTools.H"
#include "inputChecks.H"

using namespace Foam;
using namespace Foam::slurry;

TEST(inputChecks, unknownEntryListsValidOnes)
{
    const dictionary d = slurryTest::dictionaryFromString
    (
        "density 1000; densty 1000;"
    );
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ input::checkEntries(d, {"density", "viscosity"}); }
    );
    EXPECT_NE(msg.find("'densty'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("viscosity"), std::string::npos) << msg;
}


TEST(inputChecks, coeffsAllowedOnRequest)
{
    const dictionary d = slurryTest::dictionaryFromString
    (
        "model powerLaw; powerLawCoeffs { K 1; }"
    );
    input::checkEntries(d, {"model"}, true);
    EXPECT_FALSE(slurryTest::errorMessage
    (
        [&]{ input::checkEntries(d, {"model"}, false); }
    ).empty());
}


TEST(inputChecks, rangesNameEntryAndQuantity)
{
    const dictionary d = slurryTest::dictionaryFromString
    (
        "rho -1000; e 1.5; n 0; N 3; U (1 2 3); w foo;"
    );
    std::string msg = slurryTest::errorMessage
    (
        [&]{ input::readPositive(d, "rho", "density [kg/m^3]"); }
    );
    EXPECT_NE(msg.find("'rho'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("density"), std::string::npos) << msg;
    EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;

    msg = slurryTest::errorMessage
    (
        [&]{ input::readInRange(d, "e", 0, 1, "restitution"); }
    );
    EXPECT_NE(msg.find("'e'"), std::string::npos) << msg;

    msg = slurryTest::errorMessage
    (
        [&]{ input::readPositive(d, "missing", "anything"); }
    );
    EXPECT_NE(msg.find("'missing'"), std::string::npos) << msg;

    msg = slurryTest::errorMessage
    (
        [&]{ input::readChoice(d, "w", {"bar", "baz"}); }
    );
    EXPECT_NE(msg.find("baz"), std::string::npos) << msg;

    EXPECT_DOUBLE_EQ(input::readInRange(d, "n", 0, 1, "n"), 0);
    EXPECT_EQ(input::readLabelAtLeast(d, "N", 1, "count"), 3);
    EXPECT_DOUBLE_EQ(input::readVector(d, "U", "velocity").y(), 2);
    EXPECT_DOUBLE_EQ(input::readPositiveOrDefault(d, "absent", 4, "x"), 4);
}

// ************************************************************************* //
