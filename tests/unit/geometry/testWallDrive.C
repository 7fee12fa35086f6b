/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    wallDrive: the piecewise-linear angular speed a controller sets while
    the run goes, its exact angle, wallMotion turning with it, and the
    drives of a run held on its registry.

\*---------------------------------------------------------------------------*/

#include "wallDrive.H"
#include "wallMotion.H"
#include "slurryTestTools.H"
#include "Time.H"
#include "OSspecific.H"
#include "IStringStream.H"

#include <fstream>
#include <memory>

#include <gtest/gtest.h>
#include <cmath>

using namespace Foam;
using namespace Foam::slurry;

TEST(wallDrive, rampsHoldsAndIntegratesExactly)
{
    wallDrive d;
    EXPECT_EQ(d.omega(1.0), 0);
    d.rampTo(0, 10, 0.1);
    EXPECT_DOUBLE_EQ(d.omega(0.05), 5);
    EXPECT_DOUBLE_EQ(d.omega(0.5), 10);
    EXPECT_DOUBLE_EQ(d.alpha(0.05), 100);
    EXPECT_DOUBLE_EQ(d.alpha(0.5), 0);
    // Ramp area 0.5*0.1*10, then 10 rad/s
    EXPECT_NEAR(d.integral(0, 1), 0.5 + 9, 1e-12);

    // A later ramp keeps the past: from t = 1 to 20 rad/s over 0.2 s
    d.rampTo(1, 20, 0.2);
    EXPECT_DOUBLE_EQ(d.omega(0.5), 10);
    EXPECT_DOUBLE_EQ(d.omega(1.1), 15);
    EXPECT_NEAR(d.integral(0, 2), 9.5 + 0.2*15 + 0.8*20, 1e-12);
    EXPECT_NEAR(d.integral(0.9, 1.1), 0.1*10 + 0.1*12.5, 1e-12);
}


TEST(wallDrive, rampFromMidRampReplacesTheFuture)
{
    wallDrive d;
    d.rampTo(0, 10, 1);
    d.rampTo(0.5, 0, 0.5);     // turn back half way: 5 -> 0 over 0.5 s
    EXPECT_DOUBLE_EQ(d.omega(0.5), 5);
    EXPECT_DOUBLE_EQ(d.omega(0.75), 2.5);
    EXPECT_DOUBLE_EQ(d.omega(2), 0);
    EXPECT_NEAR(d.integral(0, 2), 0.5*0.5*5 + 0.5*0.5*5, 1e-12);
}


TEST(wallDrive, stateRoundTrip)
{
    wallDrive a;
    a.rampTo(0, 3, 0.01);
    a.rampTo(0.3, 7, 0.02);
    std::map<std::string, double> s;
    a.saveState("drive", s);
    wallDrive b;
    b.restoreState("drive", s);
    for (const scalar t : {0.0, 0.005, 0.2, 0.31, 0.4})
    {
        EXPECT_EQ(a.omega(t), b.omega(t));
        EXPECT_EQ(a.integral(0, t), b.integral(0, t));
    }
}


namespace
{

//- A Time on a scratch case: the registry that drives live on
std::unique_ptr<Foam::Time> scratchTime(const std::string& name)
{
    const Foam::fileName dir(slurryTest::scratchDir(name));
    Foam::mkDir(dir/"system");
    std::ofstream(dir/"system"/"controlDict")
        << "FoamFile { version 2.0; format ascii; class dictionary;"
           " object controlDict; }\n"
           "application sphDemFoam; startFrom startTime; startTime 0;\n"
           "stopAt endTime; endTime 1; deltaT 1; writeControl timeStep;\n"
           "writeInterval 1;\n";
    return std::unique_ptr<Foam::Time>
    (
        new Foam::Time
        (
            Foam::Time::controlDictName, dir.path(), dir.name(),
            "system", "constant", false, false
        )
    );
}

} // End anonymous namespace


TEST(wallDrive, wallMotionTurnsWithTheNamedDrive)
{
    const auto runTime = scratchTime("wallDriveMotion");
    const dictionary wallDict
    (
        IStringStream
        (
            "motion { origin (0 0 0); axis (0 0 1); drive testBob; }"
        )()
    );
    wallMotion m(wallDict, runTime.get());
    ASSERT_TRUE(m.moving());
    ASSERT_TRUE(bool(m.drive()));
    wallDrive::named(*runTime, "testBob")->rampTo(0, 2, 0.5);
    EXPECT_DOUBLE_EQ(m.omega(1), 2);
    // Angle at t = 1: 0.5 (ramp) + 1 (held): the point (1 0 0) turns by it
    const wallMotion::pose p = m.at(1);
    const vec3 x = p.position(vec3(1, 0, 0), vec3::Zero());
    EXPECT_NEAR(std::atan2(x[1], x[0]), 1.5, 1e-12);
    EXPECT_NEAR(p.omega[2], 2, 1e-12);
}


// Drives live on their run's registry: two runs in one process, each
// with a drive named bob, turn their walls independently
TEST(wallDrive, drivesOfTwoRunsAreTheirOwn)
{
    const auto runA = scratchTime("wallDriveRunA");
    const auto runB = scratchTime("wallDriveRunB");
    const auto a = wallDrive::named(*runA, "bob");
    const auto b = wallDrive::named(*runB, "bob");
    EXPECT_NE(a.get(), b.get());
    EXPECT_EQ(a.get(), wallDrive::named(*runA, "bob").get());
    a->rampTo(0, 3, 0);
    EXPECT_DOUBLE_EQ(a->omega(1), 3);
    EXPECT_DOUBLE_EQ(b->omega(1), 0);
}


// A drive needs a run: a dictionary that belongs to no case has none
TEST(wallDrive, driveWithoutARunIsAnError)
{
    const dictionary wallDict
    (
        IStringStream("motion { origin (0 0 0); drive bob; }")()
    );
    EXPECT_THROW(wallMotion m(wallDict), Foam::error);
}


TEST(wallDrive, omegaAndDriveTogetherAreAnError)
{
    const dictionary wallDict
    (
        IStringStream
        (
            "motion { origin (0 0 0); drive b; omega constant 1; }"
        )()
    );
    // (fatal errors throw in every test binary: slurryTestMain.H)
    EXPECT_THROW(wallMotion m(wallDict), Foam::error);
}


// ************************************************************************* //
