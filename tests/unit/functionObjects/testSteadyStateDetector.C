/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    steadyStateDetector: an exponential relaxation is declared steady only
    once its remaining drift is below the tolerance, whatever the window
    length relative to the relaxation time; noise about a level is
    steady; a steady ramp never is.

\*---------------------------------------------------------------------------*/

#include "steadyStateDetector.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

// Feed m(t) = 1 - exp(-t/tau) in steps of dt until steady; time of the
// decision (or -1)
scalar steadyTime
(
    steadyStateDetector& d,
    const scalar tau,
    const scalar dt,
    const scalar tEnd
)
{
    for (scalar t = dt; t < tEnd; t += dt)
    {
        if (d.add(1 - std::exp(-(t - 0.5*dt)/tau), dt))
        {
            return t;
        }
    }
    return -1;
}

} // End anonymous namespace


TEST(steadyStateDetector, exponentialRelaxationWithinTolerance)
{
    const scalar tau = 0.01, tol = 0.005;
    // Windows from a tenth to twice the relaxation time
    for (const scalar window : {0.001, 0.003, 0.01, 0.02})
    {
        steadyStateDetector d(window, tol);
        const scalar t = steadyTime(d, tau, 1e-5, 1.0);
        ASSERT_GT(t, 0) << "window " << window;
        // The recorded value is within the tolerance of the level 1 ...
        EXPECT_LT(std::abs(d.value() - 1), tol) << "window " << window;
        // ... and the wait is not much longer than needed: the remaining
        // deviation at the decision is not below tol/100
        EXPECT_GT(std::exp(-(t - 3*window)/tau), tol/100)
            << "window " << window << ", steady at " << t;
    }
}


TEST(steadyStateDetector, noiseAboutALevelIsSteady)
{
    steadyStateDetector d(0.01, 0.005);
    scalar t = 0;
    bool steady = false;
    unsigned s = 12345;
    for (int k = 0; k < 100000 && !steady; ++k)
    {
        s = 1664525u*s + 1013904223u;
        const scalar noise = 0.02*(scalar(s)/4294967296.0 - 0.5);
        steady = d.add(2 + noise, 1e-4);
        t += 1e-4;
    }
    ASSERT_TRUE(steady);
    EXPECT_NEAR(d.value(), 2, 0.01);
    EXPECT_LT(t, 0.1);
}


TEST(steadyStateDetector, noisySlowApproachIsNotCutShort)
{
    // A 2 % overshoot relaxing with tau, plus noise of 0.1 % amplitude,
    // windows of tau/2: the value recorded is within the tolerance
    const scalar tau = 0.025, tol = 0.003, dt = 1e-5;
    for (unsigned seed : {1u, 7u, 42u, 1234u})
    {
        steadyStateDetector d(0.5*tau, tol);
        unsigned s = seed;
        bool steady = false;
        scalar t = 0;
        while (!steady && t < 2)
        {
            s = 1664525u*s + 1013904223u;
            const scalar noise = 0.002*(scalar(s)/4294967296.0 - 0.5);
            t += dt;
            steady = d.add(1 + 0.02*std::exp(-t/tau) + noise, dt);
        }
        ASSERT_TRUE(steady) << "seed " << seed;
        EXPECT_LT(std::abs(d.value() - 1), tol) << "seed " << seed;
    }
}


TEST(steadyStateDetector, linearDriftIsNeverSteady)
{
    // 0.5 per second on a level of 1 to 1.5: 0.33-0.5 % per window, which
    // does not converge, however small against the 0.5 % tolerance
    steadyStateDetector d(0.01, 0.005);
    bool steady = false;
    for (int k = 1; k < 10000 && !steady; ++k)
    {
        steady = d.add(1 + 0.5*k*1e-4, 1e-4);
    }
    EXPECT_FALSE(steady);
    EXPECT_GT(d.drift(), 1);
}


TEST(steadyStateDetector, stateRoundTripContinuesIdentically)
{
    steadyStateDetector a(0.002, 0.001), b(0.002, 0.001);
    const scalar tau = 0.005, dt = 3e-5;
    scalar t = 0;
    for (int k = 0; k < 250; ++k, t += dt)
    {
        a.add(1 - std::exp(-t/tau), dt);
    }
    std::map<std::string, double> s;
    a.saveState("d", s);
    b.restoreState("d", s);
    for (int k = 0; k < 5000; ++k, t += dt)
    {
        const scalar x = 1 - std::exp(-t/tau);
        ASSERT_EQ(a.add(x, dt), b.add(x, dt));
        ASSERT_EQ(a.value(), b.value());
        ASSERT_EQ(a.lastLength(), b.lastLength());
    }
}


TEST(steadyStateDetector, lastLengthIsTheTimeTheValueIsOver)
{
    // Steps of 3e-4 s close a 1e-3 s window after 4 steps: the value is
    // the mean of those 4 samples, over 1.2e-3 s (the window start of
    // steadyTorque.dat is tEnd - lastLength)
    steadyStateDetector d(0.001, 0.005);
    EXPECT_EQ(d.lastLength(), 0);
    const scalar dt = 3e-4;
    for (int k = 0; k < 8; ++k)
    {
        d.add(k, dt);
    }
    EXPECT_EQ(d.nWindows(), 2);
    EXPECT_NEAR(d.lastLength(), 4*dt, 1e-15);
    EXPECT_NEAR(d.value(), (4 + 5 + 6 + 7)/4.0, 1e-12);
    d.reset();
    EXPECT_EQ(d.lastLength(), 0);
}


// ************************************************************************* //
