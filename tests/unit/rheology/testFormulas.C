/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the rheology formulas (layer 1: inline functions
  of POD structs, no OpenFOAM types)
\*---------------------------------------------------------------------------*/

#include "rheologyTestTools.H"
#include "viscosityLimits.H"
#include "powerLawFormula.H"
#include "BinghamPapanastasiouFormula.H"
#include "concentrationTableFormula.H"

#include <cmath>
#include <limits>

using namespace Foam::slurry;


TEST(rheologyFormulas, papanastasiouFactorIsFiniteAtRest)
{
    const double m = 250;
    EXPECT_EQ(papanastasiouFactor(m, 0), m);

    // Small m gammaDot: against the series 1 - x/2 + x^2/6 - x^3/24
    for (const double x : {1e-14, 1e-10, 1e-8, 1e-6, 1e-4})
    {
        const double series = m*(1 - x/2 + x*x/6 - x*x*x/24);
        EXPECT_REL(papanastasiouFactor(m, x/m), series, 1e-14);
    }

    // Moderate and large: against the closed form
    for (const double x : {1e-2, 0.5, 1.0, 7.0, 40.0, 1e3, 1e12})
    {
        const double g = x/m;
        EXPECT_REL(papanastasiouFactor(m, g), (1 - std::exp(-x))/g, 1e-12);
    }

    // Both sides of the switch to the series at x = 1e-8
    for (const double x : {0.999999e-8, 1.000001e-8})
    {
        const double series = m*(1 - x/2 + x*x/6);
        EXPECT_REL(papanastasiouFactor(m, x/m), series, 2e-16);
    }
}


TEST(rheologyFormulas, papanastasiouFactorDecreases)
{
    double previous = papanastasiouFactor(10, 0);
    for (double g = 1e-12; g < 1e6; g *= 1.7)
    {
        const double f = papanastasiouFactor(10, g);
        EXPECT_LE(f, previous) << "at gammaDot = " << g;
        previous = f;
    }
}


TEST(rheologyFormulas, limitsClampAndPassNaN)
{
    viscosityLimits lim;
    lim.gammaDotMin = 0.5;
    lim.muMin = 0.1;
    lim.muMax = 2;

    EXPECT_EQ(limitedShearRate(lim, 0), 0.5);
    EXPECT_EQ(limitedShearRate(lim, 3), 3);
    EXPECT_EQ(limitedViscosity(lim, 0.01), 0.1);
    EXPECT_EQ(limitedViscosity(lim, 1), 1);
    EXPECT_EQ(limitedViscosity(lim, 1e9), 2);

    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isnan(limitedShearRate(lim, nan)));
    EXPECT_TRUE(std::isnan(limitedViscosity(lim, nan)));

    // Default limits change nothing
    const viscosityLimits none;
    EXPECT_EQ(limitedShearRate(none, 0), 0);
    EXPECT_EQ(limitedViscosity(none, 1e300), 1e300);
}


TEST(rheologyFormulas, powerLawAndBinghamClosedForm)
{
    const powerLawCoeffs p{2.5, 0.4};
    EXPECT_REL
    (
        powerLawFormula::viscosity(p, 10), 2.5*std::pow(10.0, -0.6), 1e-15
    );
    EXPECT_EQ(powerLawFormula::viscosity(powerLawCoeffs{3, 1}, 0), 3);

    const BinghamPapanastasiouCoeffs b{0.02, 5, 50};
    EXPECT_EQ(BinghamPapanastasiouFormula::viscosity(b, 0), 0.02 + 5*50);
    EXPECT_REL
    (
        BinghamPapanastasiouFormula::viscosity(b, 2),
        0.02 + 5*(1 - std::exp(-100.0))/2,
        1e-14
    );
}


// The four slurries of Chen, Glowinski & Wheeler (2020), Table 1 as
// extracted from the pre-proof text (column order uncertain, see
// concentrationTableRheology.H): here only input to the interpolation
static const concentrationPoint chen2020[] =
{
    {0.30, 1.49, 0.132},
    {0.50, 6.22, 0.142},
    {0.65, 10.87, 0.244},
    {0.80, 11.87, 0.298}
};


TEST(rheologyFormulas, concentrationInterpolation)
{
    // At the table points: the table values, both interpolations
    for (const concentrationPoint& p : chen2020)
    {
        for (const bool logK : {false, true})
        {
            const powerLawCoeffs c =
                interpolatePowerLawCoeffs(chen2020, 4, p.c, logK);
            EXPECT_REL(c.K, p.K, 1e-14);
            EXPECT_REL(c.n, p.n, 1e-14);
        }
    }

    // Between points: linear n; linear or geometric K
    const powerLawCoeffs lin =
        interpolatePowerLawCoeffs(chen2020, 4, 0.4, false);
    EXPECT_REL(lin.K, 0.5*(1.49 + 6.22), 1e-14);
    EXPECT_REL(lin.n, 0.5*(0.132 + 0.142), 1e-14);

    const powerLawCoeffs lg =
        interpolatePowerLawCoeffs(chen2020, 4, 0.4, true);
    EXPECT_REL(lg.K, std::sqrt(1.49*6.22), 1e-14);
    EXPECT_REL(lg.n, 0.5*(0.132 + 0.142), 1e-14);

    // Last interval, a quarter of the way
    const powerLawCoeffs q =
        interpolatePowerLawCoeffs(chen2020, 4, 0.6875, false);
    EXPECT_REL(q.K, 10.87 + 0.25*(11.87 - 10.87), 1e-14);
    EXPECT_REL(q.n, 0.244 + 0.25*(0.298 - 0.244), 1e-14);
}
