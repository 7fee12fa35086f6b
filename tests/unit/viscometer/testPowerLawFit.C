/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the power-law fit (powerLawFit.H)
\*---------------------------------------------------------------------------*/

#include "viscometerTestTools.H"
#include "powerLawFit.H"
#include "flowCurveAnalysis.H"
#include "studentT.H"

#include <cmath>
#include <random>

using namespace Foam::slurry::viscometer;
using slurryTest::defaultSpeeds;
using slurryTest::dinGeometry;
using slurryTest::exactTorques;

namespace
{

//- Shear rates and stresses tau = K gammaDot^n exp(noise_i)
void synthetic
(
    const double K,
    const double n,
    const std::vector<double>& noise,
    std::vector<double>& gammaDot,
    std::vector<double>& tau
)
{
    gammaDot.clear();
    tau.clear();
    for (std::size_t i = 0; i < noise.size(); ++i)
    {
        const double gd = 5*std::pow(100.0, i/double(noise.size() - 1));
        gammaDot.push_back(gd);
        tau.push_back(K*std::pow(gd, n)*std::exp(noise[i]));
    }
}

} // End anonymous namespace


TEST(powerLawFit, recoversKAndNFromExactViscometerData)
{
    // The whole chain: exact power-law torques at the 8 default speeds,
    // Krieger shear rates from the local slope, bob stresses, fit
    const couetteGeometry g = dinGeometry();
    for (const double K : {0.001, 1.49, 11.87})
    {
        for (const double n : {1.0, 0.6, 0.3, 0.15})
        {
            SCOPED_TRACE("K = " + std::to_string(K)
                       + ", n = " + std::to_string(n));
            const std::vector<double> rpm = defaultSpeeds();
            const std::vector<flowCurvePoint> points = analyseFlowCurve
            (
                g, rpm, exactTorques(g, K, n, rpm), shearRateMethod::krieger
            );
            std::vector<double> gd;
            std::vector<double> tau;
            for (const flowCurvePoint& p : points)
            {
                gd.push_back(p.shearRate);
                tau.push_back(p.shearStress);
            }
            const powerLawFitResult fit = fitPowerLaw(gd, tau);
            EXPECT_EQ(fit.nPoints, 8u);
            EXPECT_REL(fit.K, K, 1e-10);
            EXPECT_REL(fit.n, n, 1e-10);
            EXPECT_NEAR(fit.rSquared, 1, 1e-12);
            ASSERT_TRUE(fit.hasInterval);
            EXPECT_LE(fit.nHigh - fit.nLow, 1e-10);
            EXPECT_LE(fit.KHigh/fit.KLow - 1, 1e-10);
        }
    }
}


TEST(powerLawFit, matchesTheTextbookFormulas)
{
    // Ordinary least squares y = a + b x in closed form: b = Sxy/Sxx,
    // a = ybar - b xbar, s^2 = SSres/(N - 2), se(b) = s/sqrt(Sxx),
    // se(a) = s sqrt(1/N + xbar^2/Sxx), R^2 = 1 - SSres/SSyy
    std::vector<double> gd;
    std::vector<double> tau;
    synthetic(2.0, 0.4, {0.03, -0.05, 0.02, 0.04, -0.01, -0.06, 0.05}, gd, tau);

    const double N = gd.size();
    double xbar = 0;
    double ybar = 0;
    for (std::size_t i = 0; i < gd.size(); ++i)
    {
        xbar += std::log(gd[i])/N;
        ybar += std::log(tau[i])/N;
    }
    double Sxx = 0;
    double Sxy = 0;
    double Syy = 0;
    for (std::size_t i = 0; i < gd.size(); ++i)
    {
        const double dx = std::log(gd[i]) - xbar;
        const double dy = std::log(tau[i]) - ybar;
        Sxx += dx*dx;
        Sxy += dx*dy;
        Syy += dy*dy;
    }
    const double b = Sxy/Sxx;
    const double a = ybar - b*xbar;
    double ssRes = 0;
    for (std::size_t i = 0; i < gd.size(); ++i)
    {
        const double r = std::log(tau[i]) - a - b*std::log(gd[i]);
        ssRes += r*r;
    }
    const double s = std::sqrt(ssRes/(N - 2));
    const double t = studentTQuantile(0.975, N - 2);

    const powerLawFitResult fit = fitPowerLaw(gd, tau);
    EXPECT_REL(fit.n, b, 1e-12);
    EXPECT_REL(fit.K, std::exp(a), 1e-12);
    EXPECT_REL(fit.rSquared, 1 - ssRes/Syy, 1e-12);
    EXPECT_REL(fit.seN, s/std::sqrt(Sxx), 1e-10);
    EXPECT_REL(fit.seLnK, s*std::sqrt(1/N + xbar*xbar/Sxx), 1e-10);
    EXPECT_REL(fit.tQuantile, t, 1e-14);
    EXPECT_REL(fit.nLow, b - t*s/std::sqrt(Sxx), 1e-10);
    EXPECT_REL(fit.nHigh, b + t*s/std::sqrt(Sxx), 1e-10);
    EXPECT_REL(fit.KLow, std::exp(a - t*fit.seLnK), 1e-12);
    EXPECT_REL(fit.KHigh, std::exp(a + t*fit.seLnK), 1e-12);
    EXPECT_LT(fit.KLow, fit.K);
    EXPECT_GT(fit.KHigh, fit.K);
}


TEST(powerLawFit, intervalCoversTheTruthAndShrinksWithLessNoise)
{
    // A fixed pseudo-noise pattern in ln tau, scaled by the amplitude:
    // the interval must contain the true K and n at every amplitude and
    // its width is proportional to the amplitude
    const std::vector<double> pattern =
        {0.8, -1.0, 0.3, 0.9, -0.6, -0.2, 0.7, -0.9};
    const double K = 1.49;
    const double n = 0.3;

    double previousWidthN = 0;
    double previousWidthLnK = 0;
    for (const double amplitude : {0.1, 0.01, 0.001})
    {
        SCOPED_TRACE("amplitude " + std::to_string(amplitude));
        std::vector<double> noise;
        for (const double e : pattern)
        {
            noise.push_back(amplitude*e);
        }
        std::vector<double> gd;
        std::vector<double> tau;
        synthetic(K, n, noise, gd, tau);
        const powerLawFitResult fit = fitPowerLaw(gd, tau);

        ASSERT_TRUE(fit.hasInterval);
        EXPECT_LT(fit.nLow, n);
        EXPECT_GT(fit.nHigh, n);
        EXPECT_LT(fit.KLow, K);
        EXPECT_GT(fit.KHigh, K);
        EXPECT_LT(fit.rSquared, 1);

        const double widthN = fit.nHigh - fit.nLow;
        const double widthLnK = std::log(fit.KHigh/fit.KLow);
        EXPECT_GT(widthN, 0);
        if (previousWidthN > 0)
        {
            EXPECT_REL(widthN, previousWidthN/10, 1e-6);
            EXPECT_REL(widthLnK, previousWidthLnK/10, 1e-6);
        }
        previousWidthN = widthN;
        previousWidthLnK = widthLnK;
    }
}


TEST(powerLawFit, coverageIsNinetyFivePercent)
{
    // Gaussian noise in ln tau (fixed seed): the 95 % intervals of
    // ordinary least squares are exact, so over 2000 fits of 5 points
    // (3 dof, t = 3.18) about 95 % contain the truth; 0.93 - 0.97 is
    // +- 4 binomial standard deviations
    std::mt19937 gen(20200211);
    std::normal_distribution<double> normal(0, 0.05);
    const int trials = 2000;
    int nCovered = 0;
    int KCovered = 0;
    for (int trial = 0; trial < trials; ++trial)
    {
        std::vector<double> noise(5);
        for (double& e : noise)
        {
            e = normal(gen);
        }
        std::vector<double> gd;
        std::vector<double> tau;
        synthetic(1.49, 0.3, noise, gd, tau);
        const powerLawFitResult fit = fitPowerLaw(gd, tau);
        nCovered += (fit.nLow < 0.3 && 0.3 < fit.nHigh);
        KCovered += (fit.KLow < 1.49 && 1.49 < fit.KHigh);
    }
    EXPECT_NEAR(nCovered/double(trials), 0.95, 0.02);
    EXPECT_NEAR(KCovered/double(trials), 0.95, 0.02);
}


TEST(powerLawFit, twoPointsFitWithoutInterval)
{
    const powerLawFitResult fit = fitPowerLaw({10, 100}, {2, 4});
    EXPECT_EQ(fit.nPoints, 2u);
    EXPECT_REL(fit.n, std::log10(2.0), 1e-14);
    EXPECT_REL(fit.K, 2/std::pow(10, std::log10(2.0)), 1e-14);
    EXPECT_DOUBLE_EQ(fit.rSquared, 1);
    EXPECT_FALSE(fit.hasInterval);
    EXPECT_TRUE(std::isnan(fit.nLow));
    EXPECT_TRUE(std::isnan(fit.KHigh));
}


TEST(powerLawFit, badInputStops)
{
    using slurryTest::errorMessage;

    EXPECT_HAS
    (
        errorMessage([]() { fitPowerLaw({10}, {2}); }),
        "at least 2 are needed"
    );
    EXPECT_HAS
    (
        errorMessage([]() { fitPowerLaw({}, {}); }),
        "at least 2 are needed"
    );
    EXPECT_HAS
    (
        errorMessage([]() { fitPowerLaw({10, 20, 30}, {1, 2}); }),
        "3 shear rates but 2 shear stresses"
    );
    EXPECT_HAS
    (
        errorMessage([]() { fitPowerLaw({10, 20, 30}, {1, 0, 2}); }),
        "point 2"
    );
    EXPECT_HAS
    (
        errorMessage([]() { fitPowerLaw({10, -20, 30}, {1, 2, 3}); }),
        "must be finite and > 0"
    );
    EXPECT_HAS
    (
        errorMessage([]() { fitPowerLaw({10, 10, 10}, {1, 2, 3}); }),
        "2 distinct shear rates"
    );
}


// ************************************************************************* //
