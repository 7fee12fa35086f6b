/*---------------------------------------------------------------------------*\
  slurryFoam: bad constant/sphProperties stops 'sphDemFoam -checkInput'
  with a message naming the file and the entry.  Each test writes a tiny
  2D periodic case (40 particles) into a scratch folder, breaks one entry
  and runs the solver through std::system.  Skipped when sphDemFoam is not
  built ($SLURRY_APPBIN/sphDemFoam, see etc/bashrc).
\*---------------------------------------------------------------------------*/

#include "sphCaseTools.H"

#include <cstdlib>
#include <fstream>
#include <iterator>

using namespace sphTest;

namespace
{

std::string solver()
{
    const char* bin = std::getenv("SLURRY_APPBIN");
    if (!bin)
    {
        return std::string();
    }
    const std::string exe = std::string(bin) + "/sphDemFoam";
    return Foam::isFile(exe) ? exe : std::string();
}


const std::string goodProperties =
    "kernel              wendlandC2;\n"
    "particleSpacing     1e-4;\n"
    "hByDx               1.3;\n"
    "referenceDensity    1000;\n"
    "speedOfSound        1.0;\n"
    "viscousTerm         monaghanCleary;\n";


std::string replaceLine
(
    const std::string& text,
    const std::string& keyword,
    const std::string& line
)
{
    const std::size_t at = text.find(keyword);
    if (at == std::string::npos)
    {
        return text + line + "\n";
    }
    const std::size_t end = text.find('\n', at);
    return text.substr(0, at) + line + text.substr(end);
}


struct runResult
{
    int status;
    std::string log;
};


//- Write the case with the given sphProperties and run -checkInput
runResult checkInput(const std::string& name, const std::string& properties)
{
    const fileName dir = slurryTest::scratchDir("sphBadInput-" + name);
    caseSetup s;
    s.dim = 2;
    s.max = vec3(8e-4, 8e-4, 0);
    s.periodic = "x y";
    s.sphProperties = properties;
    s.write(dir);
    writeParticles(dir, fillBox(s.min, s.max, 1e-4));

    const fileName log = dir/"log.sphDemFoam";
    const std::string cmd =
        "'" + solver() + "' -checkInput -case '" + dir + "' > '" + log
      + "' 2>&1";
    runResult r;
    r.status = std::system(cmd.c_str());
    std::ifstream is(log);
    r.log.assign(std::istreambuf_iterator<char>(is), {});
    return r;
}


bool has(const std::string& message, const std::string& part)
{
    return message.find(part) != std::string::npos;
}


//- The run stopped (non-zero exit) and its output holds every phrase
void expectStop
(
    const runResult& r,
    const std::vector<std::string>& phrases
)
{
    EXPECT_NE(r.status, 0) << "sphDemFoam -checkInput did not fail:\n" << r.log;
    EXPECT_TRUE(has(r.log, "FOAM FATAL")) << r.log;
    for (const std::string& p : phrases)
    {
        EXPECT_TRUE(has(r.log, p)) << "'" << p << "' not in:\n" << r.log;
    }
}

} // End anonymous namespace


#define REQUIRE_SOLVER()                                                      \
    if (solver().empty())                                                     \
    {                                                                         \
        GTEST_SKIP() << "sphDemFoam not built ($SLURRY_APPBIN unset or"       \
                        " without sphDemFoam)";                               \
    }


TEST(sphBadInput, goodInputPassesTheCheck)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput("good", goodProperties);
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_TRUE(has(r.log, "Input checked: no errors")) << r.log;
    EXPECT_TRUE(has(r.log, "kernel              wendlandC2")) << r.log;
    EXPECT_TRUE(has(r.log, "prefactor")) << r.log;
}


TEST(sphBadInput, unknownKernelListsTheValidOnes)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "kernel",
        replaceLine(goodProperties, "kernel", "kernel quinticSpline;")
    );
    expectStop
    (
        r,
        {
            "'kernel'", "sphProperties", "quinticSpline",
            "wendlandC2", "wendlandC4", "cubicSpline"
        }
    );
}


TEST(sphBadInput, negativeParticleSpacing)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "spacing",
        replaceLine(goodProperties, "particleSpacing", "particleSpacing -1e-4;")
    );
    expectStop(r, {"'particleSpacing'", "sphProperties", "must be > 0"});
}


TEST(sphBadInput, bothSpeedOfSoundAndReferenceVelocity)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "both", goodProperties + "referenceVelocity 0.1;\n"
    );
    expectStop
    (
        r, {"sphProperties", "'speedOfSound'", "'referenceVelocity'", "exactly one"}
    );
}


TEST(sphBadInput, neitherSpeedOfSoundNorReferenceVelocity)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "neither", replaceLine(goodProperties, "speedOfSound", "")
    );
    expectStop
    (
        r, {"sphProperties", "'speedOfSound'", "'referenceVelocity'", "exactly one"}
    );
}


TEST(sphBadInput, unknownViscousTermListsTheValidOnes)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "viscous",
        replaceLine(goodProperties, "viscousTerm", "viscousTerm artificial;")
    );
    expectStop
    (
        r, {"'viscousTerm'", "sphProperties", "artificial", "monaghanCleary", "morris"}
    );
}


TEST(sphBadInput, unknownViscousCalibrationListsTheValidOnes)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "calibration", goodProperties + "viscousCalibration cleary;\n"
    );
    expectStop
    (
        r, {"'viscousCalibration'", "sphProperties", "cleary", "Valid choices"}
    );
}


TEST(sphBadInput, hByDxOutOfRange)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "hByDx", replaceLine(goodProperties, "hByDx", "hByDx 0.5;")
    );
    expectStop(r, {"'hByDx'", "sphProperties", "0.5"});
}


TEST(sphBadInput, periodicBoxShorterThanTwoSupports)
{
    REQUIRE_SOLVER();
    // 8 dx periodic: fine for h = 1.3 dx, too short for h = 3 dx (2h = 6 dx)
    const runResult r = checkInput
    (
        "shortBox", replaceLine(goodProperties, "hByDx", "hByDx 3;")
    );
    expectStop(r, {"sphProperties", "support 2h", "two cut-offs"});
}


TEST(sphBadInput, negativeNeighbourSkin)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "skin", goodProperties + "neighbourSkin -0.1;\n"
    );
    expectStop(r, {"'neighbourSkin'", "sphProperties", "-0.1"});
}


TEST(sphBadInput, neighbourSkinCutOnAShortPeriodicBox)
{
    REQUIRE_SOLVER();
    // 8 dx periodic, 2h = 2.6 dx: a skin of 2h would need 2 (5.2 dx)
    const runResult r = checkInput
    (
        "skinCut", goodProperties + "neighbourSkin 2;\n"
    );
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_TRUE(has(r.log, "reduced to fit")) << r.log;
}


TEST(sphBadInput, misspeltEntryListsTheValidOnes)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "misspelt",
        replaceLine(goodProperties, "hByDx", "hbyDx 1.3;")
    );
    expectStop(r, {"Unknown entry 'hbyDx'", "sphProperties", "hByDx"});
}


// ************************************************************************* //


// 'viscousIntegration implicit' and its sub-dictionary implicitCoeffs
TEST(sphBadInput, implicitCoeffsNonPositiveTolerance)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "implicitTolerance",
        goodProperties + "viscousIntegration implicit;\n"
        "implicitCoeffs { tolerance 0; }\n"
    );
    expectStop(r, {"'tolerance'", "sphProperties", "implicitCoeffs"});
}


TEST(sphBadInput, implicitCoeffsNonPositiveIterations)
{
    REQUIRE_SOLVER();
    for (const std::string key : {"maxIterations", "picardIterations"})
    {
        const runResult r = checkInput
        (
            "implicit" + key,
            goodProperties + "viscousIntegration implicit;\n"
            "implicitCoeffs { " + key + " 0; }\n"
        );
        expectStop(r, {"'" + key + "'", "sphProperties", "implicitCoeffs"});
    }
}


TEST(sphBadInput, implicitCoeffsUnknownEntryListsTheValidOnes)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "implicitUnknown",
        goodProperties + "viscousIntegration implicit;\n"
        "implicitCoeffs { tolerence 1e-6; }\n"
    );
    expectStop
    (
        r,
        {
            "'tolerence'", "implicitCoeffs", "tolerance", "maxIterations",
            "picardIterations"
        }
    );
}


TEST(sphBadInput, implicitCoeffsWithExplicitIntegration)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "implicitCoeffsExplicit",
        goodProperties + "implicitCoeffs { tolerance 1e-6; }\n"
    );
    expectStop(r, {"'implicitCoeffs'", "viscousIntegration implicit"});
}


TEST(sphBadInput, unknownViscousIntegrationListsTheValidOnes)
{
    REQUIRE_SOLVER();
    const runResult r = checkInput
    (
        "viscousIntegration",
        goodProperties + "viscousIntegration crankNicolson;\n"
    );
    expectStop
    (
        r, {"'viscousIntegration'", "crankNicolson", "explicit", "implicit"}
    );
}
