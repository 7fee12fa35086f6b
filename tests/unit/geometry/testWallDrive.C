/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    wallDrive: the piecewise-linear angular speed a controller sets while
    the run goes, its exact angle, and wallMotion turning with it.

\*---------------------------------------------------------------------------*/

#include "wallDrive.H"
#include "wallMotion.H"
#include "IStringStream.H"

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


TEST(wallDrive, wallMotionTurnsWithTheNamedDrive)
{
    const dictionary wallDict
    (
        IStringStream
        (
            "motion { origin (0 0 0); axis (0 0 1); drive testBob; }"
        )()
    );
    wallMotion m(wallDict);
    ASSERT_TRUE(m.moving());
    ASSERT_TRUE(bool(m.drive()));
    wallDrive::named("testBob")->rampTo(0, 2, 0.5);
    EXPECT_DOUBLE_EQ(m.omega(1), 2);
    // Angle at t = 1: 0.5 (ramp) + 1 (held): the point (1 0 0) turns by it
    const wallMotion::pose p = m.at(1);
    const vec3 x = p.position(vec3(1, 0, 0), vec3::Zero());
    EXPECT_NEAR(std::atan2(x[1], x[0]), 1.5, 1e-12);
    EXPECT_NEAR(p.omega[2], 2, 1e-12);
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
