/*---------------------------------------------------------------------------*\
  slurryFoam: validation of the tangential (Mindlin + Coulomb) contact with
  damping, Chung & Ooi (2011) test 6: normal impact of a spinning sphere on
  a rigid plane at constant normal velocity and varying initial spin.  In
  the gross-sliding regime the ratio of the contact-point velocities after
  and before impact is checked against the rigid-body closed form; below
  it (sticking and micro-slip, no closed form) the results are checked
  against the bounds of Coulomb friction and for a monotone trend of the
  friction impulse
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"

using namespace demTest;

namespace
{

// Test 6 set-up, reference/validation.md section 3.1: V_n = 0.2 m/s,
// R = 0.1 m, mu = 0.4, e = 0.5, rigid plane, no initial tangential
// velocity of the centre; spheres of Al alloy (70 GPa, 0.33, 2700; status
// [V], Kratos + Yade header) or nylon (2.5 GPa, 0.40, 1000; status [M]:
// standard values, not checked against the paper)
const double Vn = 0.2, R = 0.1, mu = 0.4, eN = 0.5;

struct material { const char* name; double Y, nu, rho; };
const material alAlloy{"Al_alloy", 7.0e10, 0.33, 2700};
const material nylon{"nylon", 2.5e9, 0.40, 1000};


struct rebound
{
    double Vst;         // contact-point tangential velocity before [m/s]
    double beta;        // -V'_st/V_st
    double impulse;     // friction impulse/(mu m (1 + e_n) V_n)
    double en;          // normal restitution
    double deltaMax;    // largest overlap [m]
    double maxFrictionRatio;
};


//- Impact with initial spin omega0 [rad/s].  The sphere falls along -z
//  onto the plane z = 0 spinning about -y, so that its contact point moves
//  along +x at V_st = R omega0 (omega0 > 0 counter-clockwise in Chung &
//  Ooi's axes, x tangential and y normal; beta does not depend on the
//  sign).
rebound impact(const material& m, const double omega0)
{
    const contactLaw l =
        law(tangentialModel::mindlin, dampingModel::viscoelastic);
    const pairCoeffs c = coeffs(m.Y, m.nu, rigid, 0, eN, mu);

    rigidSphere s = rigidSphere::solid(R, m.rho);
    const double tc = hertzContactTime(s.mass, R, c.Ystar, Vn);
    const double dt = tc/1000;
    s.position = vec3(0, 0, R + 2.5*Vn*dt);
    s.velocity = vec3(0, 0, -Vn);
    s.angularVelocity = vec3(0, -omega0, 0);

    twoBodySystem sys(l, c, s, planeWall());
    const impactSummary r = sys.runImpact(dt, 5*tc);
    EXPECT_TRUE(r.completed) << m.name << " omega0 = " << omega0;

    const rigidSphere& o = sys.sphere();
    rebound b;
    // Contact point velocity v + omega x (-R e_z): x part v_x - R omega_y
    b.Vst = R*omega0;
    b.beta = -(o.velocity.x() - R*o.angularVelocity.y())/b.Vst;
    b.en = o.velocity.z()/Vn;
    b.impulse = -o.velocity.x()/(mu*(1 + b.en)*Vn);
    b.deltaMax = r.maxOverlap;
    b.maxFrictionRatio = r.maxFrictionRatio;
    return b;
}


//- Initial spins: V_st/V_n = tan(theta) for theta = 5, 7.5, ... 85 deg,
//  i.e. omega0 = 2 tan(theta) rad/s, 0.175 to 22.9 rad/s (the values of
//  Chung & Ooi's tests 6 and 7 at every 5 deg, with the points between)
double spin(const int i)
{
    const double theta = (5 + 2.5*i)*demPi/180;
    return (Vn/R)*std::tan(theta);
}

const int nSpins = 33;

} // End anonymous namespace


TEST(demChungOoiTest6, slidingRegimeMatchesRigidBodyClosedForm)
{
    // Gross sliding for x = 3.5 mu (1 + e) V_n/V_st < 1 (validation.md
    // 3.3, [C]): the friction impulse is mu m (1 + e) V_n, and
    // beta = -V'_st/V_st = x - 1.
    //
    // The closed form is written in terms of the normal impulse, hence of
    // the restitution the contact produces.  With the attractive normal
    // force clipped (contactLaw.H, the usual choice) an input e = 0.5
    // gives e_n = 0.5503 (validation.md 3.4, table
    // restitution_vs_damping_hertz.csv, [C]); x is computed with the e_n
    // measured in the same run, and e_n itself is checked against 0.5503
    // to 1e-3 (time-step error at tc/1000 is ~1e-4).  Using e = 0.5
    // instead would shift beta by ~0.03: printed, not asserted.
    //
    // As in test 5 the lever of the friction force is R - delta, not R:
    // the spin change falls short by at most delta_max/R, which lowers
    // beta by at most (5/7) x delta_max/R (below 3e-4 for Al alloy, 7e-4
    // for nylon).  So x - 1 - (5/7) x delta_max/R - 1e-5 <= beta <=
    // x - 1 + 1e-5 (1e-5 for the time step), and the centre, which has no
    // lever, takes the full friction impulse to 1e-6.
    for (const material& m : {alAlloy, nylon})
    {
        const std::string n(m.name);
        double worstBeta = 0, worstImpulse = 0, worstNominal = 0;
        double en = 0;
        int nSliding = 0;
        for (int i = 0; i < nSpins; ++i)
        {
            const double omega0 = spin(i);
            const rebound b = impact(m, omega0);
            const double x = 3.5*mu*(1 + b.en)*Vn/b.Vst;
            if (!(x < 1))
            {
                continue;
            }
            ++nSliding;
            en = b.en;

            const double leverBound = (5.0/7.0)*x*b.deltaMax/R;
            const double eBeta = b.beta - (x - 1);
            const double xNominal = 3.5*mu*(1 + eN)*Vn/b.Vst;
            worstBeta = std::max(worstBeta, std::fabs(eBeta));
            worstImpulse = std::max(worstImpulse, std::fabs(b.impulse - 1));
            worstNominal =
                std::max(worstNominal, std::fabs(b.beta - (xNominal - 1)));

            EXPECT_LE(eBeta, 1e-5) << n << " omega0 = " << omega0;
            EXPECT_GE(eBeta, -leverBound - 1e-5)
                << n << " omega0 = " << omega0;
            EXPECT_LT(std::fabs(b.impulse - 1), 1e-6)
                << n << " omega0 = " << omega0;
            EXPECT_NEAR(b.en, 0.5503, 1e-3) << n;
            EXPECT_LE(b.maxFrictionRatio, 1 + 1e-12);
            EXPECT_GT(b.maxFrictionRatio, 0.999);
        }
        // theta = 67.5 ... 85 deg
        EXPECT_EQ(nSliding, 8) << n;

        report(n + "_normalRestitution", en);
        report(n + "_slidingBetaWorstAbsErr", worstBeta);
        report(n + "_slidingImpulseWorstRelErr", worstImpulse);
        report(n + "_slidingBetaWorstAbsErrWithInputE", worstNominal);
    }
}


TEST(demChungOoiTest6, stickingRegimeIsBoundedAndImpulseMonotone)
{
    // For x >= 1 the contact point sticks for part of the impact and the
    // result depends on the tangential stiffness and damping: no closed
    // form.  What holds whatever the model:
    //   - Coulomb: the friction impulse is between 0 and
    //     mu m (1 + e_n) V_n, in the direction that slows the contact
    //     point;
    //   - the impulse grows with the initial spin (monotone, slack 1e-9
    //     for rounding) and is the full Coulomb impulse in the sliding
    //     regime;
    //   - |beta| <= 1: the contact point cannot leave faster than it came
    //     (no energy input).
    const double slack = 1e-9;

    for (const material& m : {alAlloy, nylon})
    {
        const std::string n(m.name);
        std::cout << "    " << n << ": omega0  x  beta  impulse" << std::endl;

        double prevImpulse = 0, worstDecrease = 0;
        double betaMin = 0, betaMax = 0;
        for (int i = 0; i < nSpins; ++i)
        {
            const double omega0 = spin(i);
            const rebound b = impact(m, omega0);
            const double x = 3.5*mu*(1 + b.en)*Vn/b.Vst;
            std::cout
                << "      " << std::setw(8) << omega0
                << "  " << std::setw(8) << x
                << "  " << std::setw(10) << b.beta
                << "  " << std::setw(10) << b.impulse << std::endl;

            EXPECT_GE(b.impulse, -slack) << n << " omega0 = " << omega0;
            EXPECT_LE(b.impulse, 1 + slack) << n << " omega0 = " << omega0;
            worstDecrease = std::max(worstDecrease, prevImpulse - b.impulse);
            EXPECT_GE(b.impulse, prevImpulse - slack)
                << n << " omega0 = " << omega0;
            prevImpulse = b.impulse;

            if (x >= 1)
            {
                EXPECT_LE(std::fabs(b.beta), 1) << n << " omega0 = " << omega0;
                betaMin = std::min(betaMin, b.beta);
                betaMax = std::max(betaMax, b.beta);
            }
        }
        // The largest spin slides
        EXPECT_NEAR(prevImpulse, 1, 1e-6) << n;

        report(n + "_stickingBetaMin", betaMin);
        report(n + "_stickingBetaMax", betaMax);
        report(n + "_impulseWorstDecrease", worstDecrease);
    }
}


// ************************************************************************* //
