/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the coupling input checks: bad input stops with
  a message naming the entry or argument and what was expected
\*---------------------------------------------------------------------------*/

#include "couplingTestTools.H"
#include "dragModel.H"
#include "settlingVelocity.H"
#include "couplingKernel.H"

#include <cmath>
#include <limits>
#include <string>

using namespace Foam::slurry;
using slurryTest::buildDrag;
using slurryTest::dictionaryFromString;
using slurryTest::errorMessage;

namespace
{

std::string failure(const std::string& text)
{
    return errorMessage([&text]() { buildDrag(text); });
}


std::string kernelFailure
(
    const std::string& text,
    const int dim = 3,
    const double dRef = 1e-3
)
{
    return errorMessage
    (
        [&]() { couplingKernel k(dictionaryFromString(text), dim, dRef); }
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Drag models * * * * * * * * * * * * * * * //

TEST(couplingBadInput, unknownDragModelListsTheValidOnes)
{
    const std::string msg = failure("dragModel diFelice;");
    EXPECT_HAS(msg, "diFelice");
    for (const char* valid : {"DiFelice", "ErgunWenYu", "Beetstra", "Stokes"})
    {
        EXPECT_HAS(msg, valid);
    }
}


TEST(couplingBadInput, missingDragModelListsTheValidOnes)
{
    const std::string msg = failure("coupling twoWay;");
    EXPECT_HAS(msg, "dragModel");
    EXPECT_HAS(msg, "DiFelice");
    EXPECT_HAS(msg, "Beetstra");
}


TEST(couplingBadInput, otherEntriesOfCouplingPropertiesAreLeftAlone)
{
    // The caller owns them; only dragModel and <model>Coeffs are read
    auto drag = buildDrag
    (
        "coupling twoWay; subSteps 10; dragModel DiFelice;"
        " BeetstraCoeffs {} fluidFraction { hByD 2; }"
    );
    EXPECT_EQ(drag->type(), "DiFelice");
}


TEST(couplingBadInput, unknownCoeffsEntry)
{
    std::string msg = failure
    (
        "dragModel ErgunWenYu; ErgunWenYuCoeffs { epsSwich 0.7; }"
    );
    EXPECT_HAS(msg, "epsSwich");
    EXPECT_HAS(msg, "epsSwitch");

    msg = failure("dragModel DiFelice; DiFeliceCoeffs { chi 3.7; }");
    EXPECT_HAS(msg, "chi");
}


TEST(couplingBadInput, epsSwitchOutOfRange)
{
    for (const char* v : {"0", "-0.1", "1.2"})
    {
        const std::string msg = failure
        (
            std::string("dragModel ErgunWenYu; ErgunWenYuCoeffs { epsSwitch ")
          + v + "; }"
        );
        EXPECT_HAS(msg, "epsSwitch");
    }
}


TEST(couplingBadInput, badDragArguments)
{
    auto drag = buildDrag("dragModel DiFelice;");
    const double nan = std::numeric_limits<double>::quiet_NaN();

    const struct
    {
        double d, eps, rhoF, mu, u;
        const char* name;
        const char* expected;
    } cases[] =
    {
        {-1e-3, 0.5, 1000, 1e-3, 0.1, "d = -0.001", "> 0"},
        {0, 0.5, 1000, 1e-3, 0.1, "d = 0", "> 0"},
        {1e-3, 0, 1000, 1e-3, 0.1, "eps = 0", "(0, 1]"},
        {1e-3, 1.2, 1000, 1e-3, 0.1, "eps = 1.2", "(0, 1]"},
        {1e-3, -0.5, 1000, 1e-3, 0.1, "eps = -0.5", "(0, 1]"},
        {1e-3, 0.5, 0, 1e-3, 0.1, "rhoF = 0", "> 0"},
        {1e-3, 0.5, 1000, -1, 0.1, "mu = -1", "> 0"},
        {1e-3, 0.5, 1000, 1e-3, -0.1, "magUr = -0.1", ">= 0"},
        {1e-3, 0.5, 1000, 1e-3, nan, "magUr = nan", "finite"},
        {1e-3, nan, 1000, 1e-3, 0.1, "eps = nan", "finite"}
    };

    for (const auto& c : cases)
    {
        const std::string msg = errorMessage
        (
            [&]() { drag->beta(c.d, c.eps, c.rhoF, c.mu, c.u); }
        );
        EXPECT_HAS(msg, c.name);
        EXPECT_HAS(msg, c.expected);
        EXPECT_HAS(msg, "DiFelice");
    }

    // force() checks as well
    EXPECT_HAS
    (
        errorMessage([&]() { drag->force(1e-3, 1.5, 1000, 1e-3, vec3(0, 0, 1)); }),
        "eps = 1.5"
    );

    // A sweep checked for debugging names the particle
    std::vector<double> d(3, 1e-3), eps = {1, 0.5, 1.01}, rho(3, 1000), mu(3, 1e-3);
    std::vector<vec3> ur(3, vec3(0, 0, 0.1));
    dragSweepInputs in;
    in.n = 3;
    in.d = d.data();
    in.eps = eps.data();
    in.rhoF = rho.data();
    in.mu = mu.data();
    in.ur = ur.data();
    const std::string msg =
        errorMessage([&]() { drag->checkSweepInputs(in); });
    EXPECT_HAS(msg, "particle 2");
    EXPECT_HAS(msg, "eps = 1.01");

    in.mu = nullptr;
    EXPECT_HAS(errorMessage([&]() { drag->checkSweepInputs(in); }), "null");
}


// * * * * * * * * * * * * * * * * Settling  * * * * * * * * * * * * * * * * //

TEST(couplingBadInput, badSettlingArguments)
{
    using namespace Foam::slurry::settling;
    auto drag = buildDrag("dragModel DiFelice;");
    const dragModel& D = *drag;
    const double d = 1e-3, rP = 2500, rF = 1000, mu = 1e-3, g = 9.81;

    EXPECT_HAS
    (
        errorMessage([&]() { terminalVelocity(D, -d, rP, rF, mu, g); }),
        "particle diameter d"
    );
    EXPECT_HAS
    (
        errorMessage([&]() { terminalVelocity(D, d, rP, rF, 0, g); }),
        "viscosity mu"
    );
    EXPECT_HAS
    (
        errorMessage([&]() { terminalVelocity(D, d, rP, -1, mu, g); }),
        "fluid density rhoF"
    );
    EXPECT_HAS
    (
        errorMessage([&]() { terminalVelocity(D, d, rP, rF, mu, 0); }),
        "gravitational acceleration g"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { terminalVelocityPowerLaw(D, d, rP, rF, 0.1, -0.5, g); }
        ),
        "flow behaviour index n"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { terminalVelocityPowerLaw(D, d, rP, rF, 0, 0.5, g); }
        ),
        "consistency index K"
    );
    for (const double phi : {-0.1, 1.0, 1.5})
    {
        EXPECT_HAS
        (
            errorMessage
            (
                [&]() { hinderedSettlingVelocity(D, d, rP, rF, mu, g, phi); }
            ),
            "solids fraction phi"
        );
    }
    EXPECT_HAS
    (
        errorMessage([]() { richardsonZakiExponent(-1); }),
        "Re_t = -1"
    );
}


// * * * * * * * * * * * * * * * Fluid fraction  * * * * * * * * * * * * * * //

TEST(couplingBadInput, badFluidFractionDictionary)
{
    EXPECT_HAS(kernelFailure("kernel wendlandC2;"), "exactly one of 'h'");
    EXPECT_HAS(kernelFailure("h 1e-3; hByD 2;"), "exactly one of 'h'");
    EXPECT_HAS(kernelFailure("h -1e-3;"), "'h'");
    EXPECT_HAS(kernelFailure("hByD 2;", 3, 0), "reference DEM diameter");

    std::string msg = kernelFailure("kernel gaussian; h 1e-3;");
    EXPECT_HAS(msg, "gaussian");
    EXPECT_HAS(msg, "wendlandC2");
    EXPECT_HAS(msg, "cubicSpline");

    msg = kernelFailure("h 1e-3; epsMn 0.3;");
    EXPECT_HAS(msg, "epsMn");
    EXPECT_HAS(msg, "epsMin");

    for (const char* v : {"0", "1", "1.5", "-0.2"})
    {
        EXPECT_HAS
        (
            kernelFailure(std::string("h 1e-3; epsMin ") + v + ";"),
            "epsMin"
        );
    }

    EXPECT_HAS(kernelFailure("h 1e-3;", 1), "dimension 1");

    EXPECT_HAS
    (
        errorMessage
        (
            []() { couplingKernel k(kernels::kernelType::wendlandC2, 3, 0.0); }
        ),
        "h = 0"
    );
}


// ************************************************************************* //
