/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the rheology input checks: bad input stops with
  a message naming the entry and what was expected
\*---------------------------------------------------------------------------*/

#include "rheologyTestTools.H"
#include "rheologyModel.H"
#include "IFstream.H"

#include <string>

using namespace Foam::slurry;
using slurryTest::buildRheology;
using slurryTest::errorMessage;

namespace
{

//- The message of the error that building from text raises
std::string failure(const std::string& text)
{
    return errorMessage([&text]() { buildRheology(text); });
}

bool has(const std::string& message, const std::string& part)
{
    return message.find(part) != std::string::npos;
}

} // End anonymous namespace


#define EXPECT_HAS(message, part) \
    EXPECT_TRUE(has(message, part)) \
        << "'" << (part) << "' not in the message:\n" << (message)


TEST(rheologyBadInput, unknownModelListsTheValidOnes)
{
    const std::string msg = failure
    (
        "rheologyModel powerlaw; powerlawCoeffs { K 1; n 0.5; }"
    );
    EXPECT_HAS(msg, "powerlaw");
    for
    (
        const char* valid :
        {
            "Newtonian", "powerLaw", "BinghamPapanastasiou",
            "HerschelBulkley", "Cross", "CarreauYasuda", "Casson",
            "concentrationTable"
        }
    )
    {
        EXPECT_HAS(msg, valid);
    }
}


TEST(rheologyBadInput, missingOrUnknownTopLevelEntries)
{
    EXPECT_HAS(failure("powerLawCoeffs { K 1; n 0.5; }"), "rheologyModel");

    const std::string msg = failure
    (
        "rheologyModel powerLaw; regularisation clamp;"
        " powerLawCoeffs { K 1; n 0.5; }"
    );
    EXPECT_HAS(msg, "regularisation");
    EXPECT_HAS(msg, "rheologyModel");

    // Coeffs of other models are allowed; the selected one is required
    EXPECT_HAS
    (
        failure("rheologyModel powerLaw; CrossCoeffs { mu0 1; }"),
        "powerLawCoeffs"
    );
}


TEST(rheologyBadInput, unknownCoeffsEntryListsTheValidOnes)
{
    const std::string msg = failure
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1; n 0.5; nuMax 3; }"
    );
    EXPECT_HAS(msg, "'nuMax'");
    EXPECT_HAS(msg, "muMax");
    EXPECT_HAS(msg, "gammaDotMin");

    // Newtonian takes no limits
    EXPECT_HAS
    (
        failure("rheologyModel Newtonian; NewtonianCoeffs { mu 1; muMax 2; }"),
        "'muMax'"
    );
}


TEST(rheologyBadInput, flowIndexMustBePositive)
{
    for (const char* n : {"0", "-0.5"})
    {
        const std::string msg = failure
        (
            std::string("rheologyModel powerLaw; powerLawCoeffs { K 1; n ")
          + n + "; }"
        );
        EXPECT_HAS(msg, "Entry 'n'");
        EXPECT_HAS(msg, "> 0");
        EXPECT_HAS(msg, "powerLawCoeffs");
    }
    EXPECT_HAS
    (
        failure
        (
            "rheologyModel HerschelBulkley;"
            " HerschelBulkleyCoeffs { tauY 1; K 1; n 0; m 10; }"
        ),
        "Entry 'n'"
    );
}


TEST(rheologyBadInput, negativeCoefficientsNameTheEntry)
{
    const struct { const char* text; const char* entry; } cases[] =
    {
        {
            "rheologyModel powerLaw; powerLawCoeffs { K -2; n 0.5; }",
            "Entry 'K'"
        },
        {
            "rheologyModel Newtonian; NewtonianCoeffs { mu -1e-3; }",
            "Entry 'mu'"
        },
        {
            "rheologyModel Newtonian; NewtonianCoeffs { mu 0; }",
            "Entry 'mu'"
        },
        {
            "rheologyModel BinghamPapanastasiou;"
            " BinghamPapanastasiouCoeffs { muP 0.01; tauY -2; m 100; }",
            "Entry 'tauY'"
        },
        {
            "rheologyModel BinghamPapanastasiou;"
            " BinghamPapanastasiouCoeffs { muP -0.01; tauY 2; m 100; }",
            "Entry 'muP'"
        },
        {
            "rheologyModel Casson; CassonCoeffs { tauY 2; muC 0.005; m 0; }",
            "Entry 'm'"
        },
        {
            "rheologyModel Cross;"
            " CrossCoeffs { mu0 1; muInf 2; lambda 0.5; m 0.7; }",
            "Entry 'muInf'"
        },
        {
            "rheologyModel CarreauYasuda;"
            " CarreauYasudaCoeffs { mu0 1; muInf 0; lambda 0.5; n 0.4; a -1; }",
            "Entry 'a'"
        },
        {
            "rheologyModel powerLaw;"
            " powerLawCoeffs { K 1; n 0.5; gammaDotMin -1; }",
            "Entry 'gammaDotMin'"
        },
        {
            "rheologyModel powerLaw; powerLawCoeffs { K 1; n 0.5; muMax 0; }",
            "Entry 'muMax'"
        },
        {
            "rheologyModel powerLaw;"
            " powerLawCoeffs { K 1; n 0.5; muMin -0.1; }",
            "Entry 'muMin'"
        }
    };

    for (const auto& c : cases)
    {
        EXPECT_HAS(failure(c.text), c.entry);
    }
}


TEST(rheologyBadInput, muMinAboveMuMax)
{
    const std::string msg = failure
    (
        "rheologyModel Cross; CrossCoeffs"
        " { mu0 1; muInf 0.001; lambda 0.5; m 0.7; muMin 2; muMax 1; }"
    );
    EXPECT_HAS(msg, "'muMin'");
    EXPECT_HAS(msg, "'muMax'");
}


TEST(rheologyBadInput, unboundedViscosityAsksForMuMax)
{
    // Shear thickening without a cap
    EXPECT_HAS
    (
        failure("rheologyModel powerLaw; powerLawCoeffs { K 1; n 1.2; }"),
        "'muMax'"
    );
    EXPECT_HAS
    (
        failure
        (
            "rheologyModel CarreauYasuda;"
            " CarreauYasudaCoeffs { mu0 1; muInf 0; lambda 0.5; n 1.5; }"
        ),
        "'muMax'"
    );
    // Shear thinning with the floor switched off and no cap
    const std::string msg = failure
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1; n 0.5; gammaDotMin 0; }"
    );
    EXPECT_HAS(msg, "'muMax'");
    EXPECT_HAS(msg, "gammaDotMin");
}


TEST(rheologyBadInput, concentrationOutsideTheTable)
{
    const std::string table =
        " table ((0.30 1.49 0.132) (0.50 6.22 0.142) (0.65 10.87 0.244)); }";

    for (const char* c : {"0.2", "0.7"})
    {
        const std::string msg = failure
        (
            std::string("rheologyModel concentrationTable;")
          + " concentrationTableCoeffs { concentration " + c + ";" + table
        );
        EXPECT_HAS(msg, "Entry 'concentration'");
        EXPECT_HAS(msg, "'table'");
        EXPECT_HAS(msg, "0.65");
    }

    // A percentage instead of a mass fraction
    EXPECT_HAS
    (
        failure
        (
            "rheologyModel concentrationTable;"
            " concentrationTableCoeffs { concentration 50;" + table
        ),
        "Entry 'concentration'"
    );
}


TEST(rheologyBadInput, badTables)
{
    const std::string head =
        "rheologyModel concentrationTable;"
        " concentrationTableCoeffs { concentration 0.5; table ";

    const struct { const char* table; const char* part; } cases[] =
    {
        {"((0.3 1.49 0.132) (0.6 6.22 0.142) (0.5 10.87 0.244))", "Row 3"},
        {"((0.3 1.49 0.132) (0.3 6.22 0.142))", "increase strictly"},
        {"((0.3 1.49 0.132) (0.6 -6.22 0.142))", "Row 2"},
        {"((0.3 1.49 0.132) (0.6 6.22 0))", "flow behaviour index"},
        {"((30 1.49 0.132) (60 6.22 0.142))", "mass fraction"},
        {"((0.5 6.22 0.142))", "at least 2"}
    };

    for (const auto& c : cases)
    {
        const std::string msg = failure(head + c.table + "; }");
        EXPECT_HAS(msg, c.part);
        EXPECT_HAS(msg, "'table'");
    }

    const std::string msg = failure
    (
        head + "((0.3 1.49 0.132) (0.6 6.22 0.142)); interpolation spline; }"
    );
    EXPECT_HAS(msg, "'interpolation'");
    EXPECT_HAS(msg, "logK");
}


TEST(rheologyBadInput, messageNamesTheFile)
{
    const char* root = std::getenv("SLURRY_PROJECT_DIR");
    ASSERT_TRUE(root) << "SLURRY_PROJECT_DIR not set: source etc/bashrc";
    const Foam::fileName file =
        Foam::fileName(root)/"etc/caseDicts/rheologyProperties";

    Foam::IFstream is(file);
    ASSERT_TRUE(is.good()) << file;
    Foam::dictionary dict(is);
    dict.subDict("powerLawCoeffs").set("n", -1.0);
    dict.set("rheologyModel", Foam::word("powerLaw"));

    const std::string msg =
        errorMessage([&dict]() { rheologyModel::New(dict); });
    EXPECT_HAS(msg, "rheologyProperties");
    EXPECT_HAS(msg, "Entry 'n'");
}
