/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the flow-curve analysis (flowCurveAnalysis.H):
  Krieger local slope, shear rates, stresses, bad input
\*---------------------------------------------------------------------------*/

#include "viscometerTestTools.H"
#include "flowCurveAnalysis.H"

#include <algorithm>
#include <cmath>

using namespace Foam::slurry::viscometer;
using slurryTest::defaultSpeeds;
using slurryTest::dinGeometry;
using slurryTest::exactTorques;
using slurryTest::errorMessage;


TEST(flowCurveAnalysis, kriegerRecoversTheExactPowerLawShearRate)
{
    const couetteGeometry g = dinGeometry();
    const std::vector<double> rpm = defaultSpeeds();
    for (const double n : {1.0, 0.6, 0.3, 0.15, 0.132})
    {
        SCOPED_TRACE("n = " + std::to_string(n));
        const double K = 1.49;
        const std::vector<flowCurvePoint> points = analyseFlowCurve
        (
            g, rpm, exactTorques(g, K, n, rpm), shearRateMethod::krieger
        );
        ASSERT_EQ(points.size(), rpm.size());
        for (const flowCurvePoint& p : points)
        {
            const double exact = powerLawBobShearRate(g, n, p.omega);
            EXPECT_REL(p.flowIndex, n, 1e-12);
            EXPECT_REL(p.shearRate, exact, 1e-12);
            EXPECT_REL(p.shearStress, K*std::pow(exact, n), 1e-12);
            EXPECT_REL(p.viscosity, K*std::pow(exact, n - 1), 1e-12);
            EXPECT_REL(p.omega, omegaFromRpm(p.rpm), 1e-15);
        }
    }
}


TEST(flowCurveAnalysis, newtonianMethodIsExactForANewtonianFluid)
{
    const couetteGeometry g = dinGeometry();
    const std::vector<double> rpm = defaultSpeeds();
    const double mu = 0.0123;
    std::vector<double> M;
    for (const double r : rpm)
    {
        M.push_back(newtonianTorque(g, mu, omegaFromRpm(r)));
    }
    for (const shearRateMethod method :
         {shearRateMethod::newtonian, shearRateMethod::krieger})
    {
        for (const flowCurvePoint& p : analyseFlowCurve(g, rpm, M, method))
        {
            EXPECT_REL(p.viscosity, mu, 1e-12);
            EXPECT_REL(p.shearRate, newtonianBobShearRate(g, p.omega), 1e-12);
        }
    }

    // For n = 0.298 the Newtonian formula is 16.5 % low (validation
    // notes section 1.3, DIN gap)
    const std::vector<flowCurvePoint> points = analyseFlowCurve
    (
        g, rpm, exactTorques(g, 1.49, 0.298, rpm), shearRateMethod::newtonian
    );
    for (const flowCurvePoint& p : points)
    {
        EXPECT_NEAR
        (
            p.shearRate/powerLawBobShearRate(g, 0.298, p.omega) - 1,
            -0.165,
            0.0005
        );
    }
}


TEST(flowCurveAnalysis, unsortedRowsAndRepeatedSpeeds)
{
    // An up-and-down ramp: rows out of order, each speed twice; the
    // result is sorted by speed, points remember their row, and repeated
    // speeds share the slope
    const couetteGeometry g = dinGeometry();
    const std::vector<double> rpm = {3.5, 35, 350, 350, 35, 3.5, 110};
    const double n = 0.3;
    const std::vector<flowCurvePoint> points = analyseFlowCurve
    (
        g, rpm, exactTorques(g, 1.49, n, rpm), shearRateMethod::krieger
    );
    ASSERT_EQ(points.size(), rpm.size());
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        if (k > 0)
        {
            EXPECT_LE(points[k - 1].rpm, points[k].rpm);
        }
        EXPECT_EQ(points[k].rpm, rpm[points[k].row]);
        EXPECT_REL(points[k].flowIndex, n, 1e-12);
        EXPECT_REL
        (
            points[k].shearRate,
            powerLawBobShearRate(g, n, points[k].omega),
            1e-12
        );
    }
    // Stable: the first 3.5 rpm row (index 0) comes before the second (5)
    EXPECT_EQ(points[0].row, 0u);
    EXPECT_EQ(points[1].row, 5u);
}


TEST(flowCurveAnalysis, localSlopeOfAGeneralCurve)
{
    // y = x^2 + x: d ln y/d ln x = (2x + 1)/(x + 1).  Central differences
    // on a geometric grid are second order inside, one-sided first order
    // at the ends
    std::vector<double> x;
    std::vector<double> y;
    for (int i = 0; i <= 40; ++i)
    {
        const double xi = 0.1*std::pow(1000.0, i/40.0);
        x.push_back(xi);
        y.push_back(xi*xi + xi);
    }
    const std::vector<double> slope = localLogSlopes(x, y);
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
    {
        EXPECT_NEAR(slope[i], (2*x[i] + 1)/(x[i] + 1), 2e-3);
    }
    EXPECT_NEAR(slope.front(), (2*x[0] + 1)/(x[0] + 1), 0.05);
    EXPECT_NEAR(slope.back(), (2*x.back() + 1)/(x.back() + 1), 0.05);

    // Exact for ln y quadratic in ln x on unequal steps
    const std::vector<double> xs = {1, 2, 7, 8};
    std::vector<double> ys;
    for (const double xi : xs)
    {
        const double l = std::log(xi);
        ys.push_back(std::exp(0.3*l + 0.05*l*l));
    }
    const std::vector<double> s = localLogSlopes(xs, ys);
    for (std::size_t i = 1; i + 1 < xs.size(); ++i)
    {
        EXPECT_NEAR(s[i], 0.3 + 0.1*std::log(xs[i]), 1e-12);
    }
}


TEST(flowCurveAnalysis, twoSpeedsAreEnough)
{
    const couetteGeometry g = dinGeometry();
    const std::vector<double> rpm = {10, 100};
    const std::vector<flowCurvePoint> points = analyseFlowCurve
    (
        g, rpm, exactTorques(g, 2, 0.5, rpm), shearRateMethod::krieger
    );
    for (const flowCurvePoint& p : points)
    {
        EXPECT_REL(p.flowIndex, 0.5, 1e-12);
    }
}


TEST(flowCurveAnalysis, badInputStops)
{
    const couetteGeometry g = dinGeometry();
    const shearRateMethod k = shearRateMethod::krieger;

    EXPECT_HAS
    (
        errorMessage([&]() { analyseFlowCurve(g, {10}, {1e-4}, k); }),
        "at least 2"
    );
    EXPECT_HAS
    (
        errorMessage([&]() { analyseFlowCurve(g, {}, {}, k); }),
        "at least 2"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(g, {10, 20, 30}, {1e-4, 0, 2e-4}, k); }
        ),
        "bob torque 0 N m"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(g, {10, 20}, {1e-4, -2e-4}, k); }
        ),
        "finite torque > 0"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(g, {10, -20}, {1e-4, 2e-4}, k); }
        ),
        "bob speed -20 rpm"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(g, {10, 10}, {1e-4, 2e-4}, k); }
        ),
        "distinct"
    );
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(g, {10, 20}, {1e-4}, k); }
        ),
        "2 speeds but 1 torques"
    );

    // Torque falling with speed: no Krieger shear rate, but newtonian works
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(g, {10, 20}, {2e-4, 1e-4}, k); }
        ),
        "shearRate newtonian"
    );
    EXPECT_EQ
    (
        analyseFlowCurve
        (
            g, {10, 20}, {2e-4, 1e-4}, shearRateMethod::newtonian
        ).size(),
        2u
    );

    const couetteGeometry inverted = {g.outerRadius, g.innerRadius, g.length};
    EXPECT_HAS
    (
        errorMessage
        (
            [&]() { analyseFlowCurve(inverted, {10, 20}, {1e-4, 2e-4}, k); }
        ),
        "innerRadius < outerRadius"
    );
}


// ************************************************************************* //
