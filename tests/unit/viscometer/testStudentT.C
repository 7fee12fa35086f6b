/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of Student's t distribution (studentT.H)
\*---------------------------------------------------------------------------*/

#include "viscometerTestTools.H"
#include "studentT.H"
#include "mathematicalConstants.H"

#include <cmath>

using namespace Foam::slurry::viscometer;


TEST(studentT, tableQuantiles)
{
    // Critical values as printed in the table of the t distribution of
    // any statistics text (3 decimals)
    const struct { double nu, t975, dt; } rows[] =
    {
        {1,   12.706, 0.0005},
        {2,   4.303,  0.0005},
        {3,   3.182,  0.0005},
        {5,   2.571,  0.0005},
        {6,   2.447,  0.0005},
        {10,  2.228,  0.0005},
        {30,  2.042,  0.0005},
        {120, 1.980,  0.0005}
    };
    for (const auto& r : rows)
    {
        EXPECT_NEAR(studentTQuantile(0.975, r.nu), r.t975, r.dt)
            << "nu = " << r.nu;
    }
    // One-sided 99.5 % and 90 %
    EXPECT_NEAR(studentTQuantile(0.995, 6), 3.707, 0.0005);
    EXPECT_NEAR(studentTQuantile(0.90, 6), 1.440, 0.0005);
}


TEST(studentT, closedFormsForOneAndTwoDegreesOfFreedom)
{
    // nu = 1 (Cauchy): t = tan(pi (p - 1/2));
    // nu = 2: t = (2p - 1)/sqrt(2 p (1 - p))
    for (const double p : {0.51, 0.6, 0.75, 0.9, 0.975, 0.995, 0.9999})
    {
        EXPECT_REL
        (
            studentTQuantile(p, 1),
            std::tan(Foam::constant::mathematical::pi*(p - 0.5)),
            1e-10
        ) << "p = " << p;
        EXPECT_REL
        (
            studentTQuantile(p, 2),
            (2*p - 1)/std::sqrt(2*p*(1 - p)),
            1e-10
        ) << "p = " << p;
    }
    EXPECT_REL(studentTQuantile(0.975, 1), 12.7062047361747, 1e-12);
}


TEST(studentT, largeDofTendsToTheNormal)
{
    // Normal quantile z(0.975) = 1.959963985
    EXPECT_NEAR(studentTQuantile(0.975, 1e7), 1.959963985, 1e-6);
}


TEST(studentT, symmetryAndInverse)
{
    for (const double nu : {1.0, 2.5, 6.0, 30.0})
    {
        EXPECT_DOUBLE_EQ(studentTQuantile(0.5, nu), 0);
        for (const double p : {0.01, 0.2, 0.7, 0.975})
        {
            const double t = studentTQuantile(p, nu);
            EXPECT_REL(studentTQuantile(1 - p, nu), -t, 1e-10);
            EXPECT_NEAR(studentTCdf(t, nu), p, 1e-13);
        }
    }
}


TEST(studentT, incompleteBeta)
{
    // I_x(1, 1) = x, I_x(a, 1) = x^a, I_x(1, b) = 1 - (1 - x)^b,
    // I_x(a, b) = 1 - I_{1-x}(b, a)
    for (const double x : {0.0, 0.1, 0.5, 0.93, 1.0})
    {
        EXPECT_NEAR(regularisedIncompleteBeta(1, 1, x), x, 1e-15);
        EXPECT_NEAR
        (
            regularisedIncompleteBeta(2.5, 1, x), std::pow(x, 2.5), 1e-14
        );
        EXPECT_NEAR
        (
            regularisedIncompleteBeta(1, 3.5, x),
            1 - std::pow(1 - x, 3.5),
            1e-14
        );
        EXPECT_NEAR
        (
            regularisedIncompleteBeta(3, 0.5, x),
            1 - regularisedIncompleteBeta(0.5, 3, 1 - x),
            1e-14
        );
    }
}


TEST(studentT, badArgumentsStop)
{
    EXPECT_HAS
    (
        slurryTest::errorMessage([]() { studentTQuantile(1.0, 6); }),
        "0 < p < 1"
    );
    EXPECT_HAS
    (
        slurryTest::errorMessage([]() { studentTQuantile(0.975, 0); }),
        "nu > 0"
    );
    EXPECT_HAS
    (
        slurryTest::errorMessage
        (
            []() { regularisedIncompleteBeta(1, 1, 1.5); }
        ),
        "0 <= x <= 1"
    );
}


// ************************************************************************* //
