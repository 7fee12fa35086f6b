/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the Tait equation of state (taitEquation.H)
\*---------------------------------------------------------------------------*/

#include "sphTestTools.H"
#include "taitEquation.H"

using Foam::slurry::taitEquation;

namespace
{

taitEquation tait(double rho0, double c0, double pB = 0)
{
    taitEquation e;
    e.rho0 = rho0;
    e.c0 = c0;
    e.gamma = 7;
    e.pBackground = pB;
    return e;
}

} // End anonymous namespace


TEST(sphTait, stiffnessIsC0SquaredRho0OverGamma)
{
    EXPECT_DOUBLE_EQ(tait(1000, 1.0).B(), 1000.0/7);
    EXPECT_DOUBLE_EQ(tait(1000, 25).B(), 625.0*1000/7);
    EXPECT_DOUBLE_EQ(tait(2650, 0.3).B(), 0.09*2650/7);
}


TEST(sphTait, referenceDensityGivesBackgroundPressure)
{
    EXPECT_EQ(tait(1000, 1.0).pressure(1000), 0);
    EXPECT_DOUBLE_EQ(tait(1000, 1.0, 250).pressure(1000), 250);
    EXPECT_DOUBLE_EQ(tait(1000, 1.0, 250).density(250), 1000);
}


TEST(sphTait, pressureFormula)
{
    // P = B [(rho/rho0)^7 - 1] + Pb, against std::pow
    const taitEquation e = tait(998.2, 12.5, 30);
    for (const double x : {0.7, 0.95, 0.999, 1.001, 1.05, 1.3})
    {
        const double expected = e.B()*(std::pow(x, 7) - 1) + 30;
        EXPECT_NEAR(e.pressure(x*998.2), expected, 1e-12*e.B()) << x;
    }
}


TEST(sphTait, densityInvertsPressure)
{
    for (const double pB : {0.0, 1e3})
    {
        const taitEquation e = tait(1000, 2.0, pB);
        // Pressures from -0.9 B (tension) to 10 B, and back
        for (double s = -0.9; s <= 10; s += 0.137)
        {
            const double p = pB + s*e.B();
            EXPECT_NEAR(e.pressure(e.density(p)), p, 1e-12*e.B())
                << "p = " << p;
        }
        for (double x = 0.75; x <= 1.4; x += 0.0173)
        {
            const double rho = 1000*x;
            EXPECT_NEAR(e.density(e.pressure(rho)), rho, 1e-12*rho)
                << "rho = " << rho;
        }
    }
}


TEST(sphTait, densityOfAStrongTensionStaysPositive)
{
    const taitEquation e = tait(1000, 1.0);
    const double rho = e.density(-5*e.B());
    EXPECT_TRUE(std::isfinite(rho));
    EXPECT_GT(rho, 0);
    EXPECT_LT(rho, 1000);
}


TEST(sphTait, soundSpeed)
{
    const taitEquation e = tait(1000, 3.0, 100);
    EXPECT_DOUBLE_EQ(e.soundSpeed(1000), 3.0);

    // c^2 = dP/drho, by central differences, off the reference density
    for (const double x : {0.9, 1.0, 1.02, 1.2})
    {
        const double rho = 1000*x;
        const double d = 1e-4;
        const double dPdrho =
            (e.pressure(rho + d) - e.pressure(rho - d))/(2*d);
        const double c = e.soundSpeed(rho);
        EXPECT_NEAR(c*c, dPdrho, 1e-6*dPdrho) << "rho = " << rho;
    }
}


// ************************************************************************* //
