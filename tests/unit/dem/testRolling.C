/*---------------------------------------------------------------------------*\
  slurryFoam: validation of rolling resistance and static friction with a
  resting contact under gravity: a sphere rolling on a plane decelerates at
  (5/7) mu_r g (EPSD and constant-torque models); a sphere on an incline
  sticks below the friction angle and slides above it, and sticks below
  the rolling-friction angle and rolls above it
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"

#include <vector>

using namespace demTest;

namespace
{

// A soft quartz-like sphere (the Usage example of materialTable) on steel
const double R = 0.01, rho = 2800, Y = 1e7, nu = 0.3;
const double Ywall = 2e11, nuWall = 0.3;
const double g = 9.81;
const double dt = 2e-5;     // ~1/70 of the tangential contact period


//- Least-squares slope of y(t)
double slope(const std::vector<double>& t, const std::vector<double>& y)
{
    const double n = t.size();
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        st += t[i];
        sy += y[i];
        stt += t[i]*t[i];
        sty += t[i]*y[i];
    }
    return (n*sty - st*sy)/(n*stt - st*st);
}


//- A sphere resting on the plane z = 0 with gravity at angle theta from
//  the normal (in the x-z plane), at its static overlap
twoBodySystem restingSphere
(
    const contactLaw& l,
    const pairCoeffs& c,
    const double thetaDeg,
    const double v0
)
{
    const double th = thetaDeg*demPi/180;
    rigidSphere s = rigidSphere::solid(R, rho);
    const double Fn = s.mass*g*std::cos(th);
    const double delta =
        std::pow(Fn/((4.0/3.0)*c.Ystar*std::sqrt(R)), 2.0/3.0);
    s.position = vec3(0, 0, R - delta);
    s.velocity = vec3(v0, 0, 0);
    // Pure rolling about the contact point, at R - delta below the centre
    s.angularVelocity = vec3(0, v0/(R - delta), 0);
    return twoBodySystem
    (
        l, c, s, planeWall(), vec3(g*std::sin(th), 0, -g*std::cos(th))
    );
}


//- Deceleration of a sphere launched in pure rolling at 1 m/s, fitted
//  over [0.2, 1.2] s (it stops at 1.43 s for mu_r = 0.1)
double rollingDeceleration(const rollingModel model, const double muR)
{
    const contactLaw l = law
    (
        tangentialModel::mindlin, dampingModel::viscoelastic, model
    );
    const pairCoeffs c = coeffs(Y, nu, Ywall, nuWall, 0.3, 0.5, muR);
    twoBodySystem sys = restingSphere(l, c, 0, 1.0);

    std::vector<double> t, v;
    bool lostContact = false;
    while (sys.time() < 1.2)
    {
        sys.step(dt);
        lostContact = lostContact || !sys.inContact();
        if (sys.time() >= 0.2)
        {
            t.push_back(sys.time());
            v.push_back(sys.sphere().velocity.x());
        }
    }
    EXPECT_FALSE(lostContact);
    // Still rolling, not sliding: contact point nearly at rest
    const double slip = sys.kinematics().tangentialVelocity.norm();
    EXPECT_LT(slip, 1e-3*sys.sphere().velocity.norm());
    return -slope(t, v);
}


struct inclineResult
{
    double drift;           // displacement along x after the transient [m]
    double acceleration;    // fitted along x [m/s^2]
    double spin;            // |omega_y| at the end [rad/s]
};


inclineResult incline
(
    const double thetaDeg,
    const double mu,
    const double muR,
    const double tEnd = 0.3
)
{
    const contactLaw l = law
    (
        tangentialModel::mindlin, dampingModel::viscoelastic,
        rollingModel::epsd
    );
    const pairCoeffs c = coeffs(Y, nu, Ywall, nuWall, 0.3, mu, muR);
    twoBodySystem sys = restingSphere(l, c, thetaDeg, 0);

    std::vector<double> t, v;
    double x0 = 0;
    const double tSettle = 0.05;
    bool settled = false;
    while (sys.time() < tEnd)
    {
        sys.step(dt);
        EXPECT_TRUE(sys.inContact());
        if (!settled && sys.time() >= tSettle)
        {
            settled = true;
            x0 = sys.sphere().position.x();
        }
        if (sys.time() >= 0.1)
        {
            t.push_back(sys.time());
            v.push_back(sys.sphere().velocity.x());
        }
    }
    inclineResult r;
    r.drift = sys.sphere().position.x() - x0;
    r.acceleration = slope(t, v);
    r.spin = std::fabs(sys.sphere().angularVelocity.y());
    return r;
}

} // End anonymous namespace


TEST(demRolling, epsdDeceleratesAtFiveSeventhsMuRG)
{
    const double muR = 0.1;
    const double a = rollingDeceleration(rollingModel::epsd, muR);
    const double expected = 5.0/7.0*muR*g;      // validation.md 4 [C]
    const double err = relErr(a, expected);
    report("epsdDeceleration", a);
    report("epsdDecelerationRelErr", err);
    EXPECT_LT(err, 0.02);
}


TEST(demRolling, constantTorqueDeceleratesAtFiveSeventhsMuRG)
{
    const double muR = 0.1;
    const double a = rollingDeceleration(rollingModel::constantTorque, muR);
    const double err = relErr(a, 5.0/7.0*muR*g);
    report("constantTorqueDeceleration", a);
    report("constantTorqueDecelerationRelErr", err);
    EXPECT_LT(err, 0.02);
}


TEST(demRolling, withoutRollingResistanceKeepsRolling)
{
    const double a = rollingDeceleration(rollingModel::none, 0);
    report("noRollingResistanceDeceleration", a);
    EXPECT_LT(std::fabs(a), 1e-3*g);
}


TEST(demStaticFriction, inclineSticksBelowFrictionAngleAndSlidesAbove)
{
    // Rolling blocked (mu_r = 1 > tan theta): a sphere behaves as a block,
    // friction angle atan(0.3) = 16.7 degrees
    const double mu = 0.3, muR = 1.0;

    const inclineResult below = incline(14.0, mu, muR);
    report("incline14deg_drift_m", below.drift);
    EXPECT_LT(std::fabs(below.drift), 1e-6);

    const double th = 19.5*demPi/180;
    const inclineResult above = incline(19.5, mu, muR);
    const double expected = g*(std::sin(th) - mu*std::cos(th));
    const double err = relErr(above.acceleration, expected);
    report("incline19p5deg_slidingAccelerationRelErr", err);
    EXPECT_GT(above.drift, 0.01);
    EXPECT_LT(err, 0.02);
    // Sliding, not rolling
    report("incline19p5deg_spinTimesR", above.spin*R);
    EXPECT_LT(above.spin*R, 1e-3);
}


TEST(demStaticFriction, inclineSticksBelowRollingFrictionAngleAndRollsAbove)
{
    // High sliding friction: rolling resistance decides, angle
    // atan(0.2) = 11.3 degrees (Ai et al.'s definition of mu_r)
    const double mu = 0.8, muR = 0.2;

    const inclineResult below = incline(9.0, mu, muR);
    report("incline9deg_drift_m", below.drift);
    EXPECT_LT(std::fabs(below.drift), 1e-6);

    const double th = 14.0*demPi/180;
    const inclineResult above = incline(14.0, mu, muR);
    // Rolling with the torque fully mobilised:
    // a = (5/7) g (sin theta - mu_r cos theta)
    const double expected = 5.0/7.0*g*(std::sin(th) - muR*std::cos(th));
    const double err = relErr(above.acceleration, expected);
    report("incline14deg_rollingAccelerationRelErr", err);
    EXPECT_GT(above.drift, 0.01);
    EXPECT_LT(err, 0.02);
}


// ************************************************************************* //
