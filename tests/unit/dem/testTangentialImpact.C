/*---------------------------------------------------------------------------*\
  slurryFoam: validation of the tangential (Mindlin + Coulomb) contact,
  Chung & Ooi (2011) test 5: oblique impact of a sphere on a rigid plane at
  constant normal velocity and varying tangential velocity, elastic.  In
  the gross-sliding regime the recoil of the contact point and the spin are
  checked against the rigid-body closed form (and against the same form
  with the lever R - delta of the contact); below it (sticking and
  micro-slip, no closed form) the results are checked against the bounds
  that Coulomb friction and energy put on them, and the spin for a
  monotone trend
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"

#include <vector>

using namespace demTest;

namespace
{

// Test 5 set-up, reference/validation.md section 3.1, status [V] (Kratos +
// pysph agree): V_n = 5 m/s, R = 1e-5 m, mu = 0.3, e = 1, rigid plane;
// spheres of steel (208 GPa, 0.30, 7850) or polyethylene (1 GPa, 0.40,
// 1400)
const double Vn = 5, R = 1e-5, mu = 0.3, eN = 1;

struct material { const char* name; double Y, nu, rho; };
const material steel{"steel", 2.08e11, 0.30, 7850};
const material polyethylene{"polyethylene", 1.0e9, 0.40, 1400};


//- Outcome of one impact, in Chung & Ooi's normalisation (units of mu V_n)
struct recoil
{
    double Vst;         // contact-point tangential velocity after impact
    double spin;        // R omega'/(mu V_n), omega' in the paper's sense
    double centre;      // tangential velocity of the centre after impact
    double en;          // normal restitution
    double deltaMax;    // largest overlap [m]
    double maxFrictionRatio;
};


//- Impact at x = V_t/(mu V_n).  The sphere moves along +x towards the
//  plane z = 0 (normal +z) without initial spin.  Chung & Ooi's axes are x
//  along the tangential incidence and y along the normal, omega positive
//  counter-clockwise about z = x cross y, which is our -y: the paper's
//  omega is -omega_y here, so that the closed form R omega'/(mu V_n) = -5
//  is compared with its sign.
recoil impact(const material& m, const double x)
{
    const double vt = x*mu*Vn;

    const contactLaw l =
        law(tangentialModel::mindlin, dampingModel::viscoelastic);
    const pairCoeffs c = coeffs(m.Y, m.nu, rigid, 0, eN, mu);

    rigidSphere s = rigidSphere::solid(R, m.rho);
    const double tc = hertzContactTime(s.mass, R, c.Ystar, Vn);
    const double dt = tc/1000;
    s.position = vec3(0, 0, R + 2.5*Vn*dt);
    s.velocity = vec3(vt, 0, -Vn);

    twoBodySystem sys(l, c, s, planeWall());
    const impactSummary r = sys.runImpact(dt, 5*tc);
    EXPECT_TRUE(r.completed) << m.name << " x = " << x;

    const rigidSphere& o = sys.sphere();
    const double scale = mu*Vn;
    recoil b;
    // Contact point velocity v + omega x (-R e_z): x part v_x - R omega_y
    b.Vst = (o.velocity.x() - R*o.angularVelocity.y())/scale;
    b.spin = -R*o.angularVelocity.y()/scale;
    b.centre = o.velocity.x()/scale;
    b.en = o.velocity.z()/Vn;
    b.deltaMax = r.maxOverlap;
    b.maxFrictionRatio = r.maxFrictionRatio;
    return b;
}

} // End anonymous namespace


TEST(demChungOoiTest5, slidingRegimeMatchesRigidBodyClosedForm)
{
    // Gross sliding for x = V_t/(mu V_n) >= 3.5 (1 + e) = 7 (validation.md
    // 3.3, [C]): the friction impulse is mu (1 + e) m V_n = 2 mu m V_n, so
    // the centre keeps x - 2, the spin is R omega'/(mu V_n) = -5 and the
    // contact point recoils at x - 7 (all in units of mu V_n).
    //
    // Rigid-body theory takes the lever of the friction force as R; the
    // contact has R - delta, so the spin falls short by the force-weighted
    // mean <delta>_F of the overlap.  For an elastic Hertz impact
    // int delta F dt = m int ddelta^2 dt (by parts) and, with the energy
    // integral, <delta>_F = J delta_max with
    // J = int_0^1 sqrt(1 - u^(5/2)) du = (2/5) B(2/5, 3/2) = 0.81757.
    // Hence two checks:
    //   - the rigid-body form, to within the bound the lever puts on it:
    //     0 <= 5 - |spin| <= 5 delta_max/R (0.6 % for steel, 2.7 % for
    //     polyethylene, whose overlap is larger), the same bound on the
    //     recoil; the centre velocity has no lever and takes 1e-6;
    //   - the lever-corrected form -5 (1 - J delta_max/R), which leaves
    //     the time-step error only (~1e-8 at tc/1000): 1e-5 relative.
    const double J =
        0.4*std::tgamma(0.4)*std::tgamma(1.5)/std::tgamma(1.9);
    EXPECT_NEAR(J, 0.81757, 1e-5);

    const double xs[] = {7, 7.5, 8, 9, 10, 12, 14, 17, 20};

    for (const material& m : {steel, polyethylene})
    {
        const pairCoeffs c = coeffs(m.Y, m.nu, rigid, 0, eN, mu);
        const double mass = rigidSphere::solid(R, m.rho).mass;
        const double deltaMax = hertzMaxOverlap(mass, R, c.Ystar, Vn);
        const double leverBound = 5*deltaMax/R;
        const double spinCorrected = -5*(1 - J*deltaMax/R);

        double worstVst = 0, worstSpin = 0, worstCentre = 0;
        double worstCorrected = 0;
        for (const double x : xs)
        {
            const recoil b = impact(m, x);

            const double eVst = std::fabs(b.Vst - (x - 7));
            const double eSpin = std::fabs(b.spin + 5);
            const double eCentre = std::fabs(b.centre - (x - 2));
            const double eCorr = relErr(b.spin, spinCorrected);
            worstVst = std::max(worstVst, eVst);
            worstSpin = std::max(worstSpin, eSpin);
            worstCentre = std::max(worstCentre, eCentre);
            worstCorrected = std::max(worstCorrected, eCorr);

            EXPECT_LT(eVst, leverBound) << m.name << " x = " << x;
            EXPECT_LT(eSpin, leverBound) << m.name << " x = " << x;
            // The lever only ever shortens the spin: never beyond -5
            EXPECT_GE(b.spin, -5 - 1e-9) << m.name << " x = " << x;
            EXPECT_LT(eCentre, 1e-6) << m.name << " x = " << x;
            EXPECT_LT(eCorr, 1e-5) << m.name << " x = " << x;

            // Elastic normal contact, and gross sliding: the Coulomb
            // limit is reached, never passed
            EXPECT_NEAR(b.en, 1, 1e-4) << m.name << " x = " << x;
            EXPECT_LT(relErr(b.deltaMax, deltaMax), 1e-3) << m.name;
            EXPECT_LE(b.maxFrictionRatio, 1 + 1e-12);
            EXPECT_GT(b.maxFrictionRatio, 0.999);
        }

        const std::string n(m.name);
        report(n + "_deltaMaxOverR", deltaMax/R);
        report(n + "_slidingRecoilWorstAbsErr", worstVst);
        report(n + "_slidingSpinWorstAbsErr", worstSpin);
        report(n + "_slidingCentreWorstAbsErr", worstCentre);
        report(n + "_slidingSpinWorstRelErrLeverCorrected", worstCorrected);
    }
}


TEST(demChungOoiTest5, microslipRegimeIsBoundedAndSpinMonotone)
{
    // Below x = 7 the contact point sticks for part of the impact and the
    // result depends on the tangential stiffness model: no closed form.
    // What holds whatever the model (units of mu V_n):
    //   - Coulomb: the friction impulse is at most 2 mu m V_n and opposes
    //     the incident slip, so x - 7 <= recoil <= x and
    //     -5 <= spin <= 0;
    //   - energy (e = 1, no tangential damping): the contact-point
    //     velocity cannot grow, recoil >= -x;
    //   - the spin grows (in magnitude) with the tangential velocity and
    //     reaches the sliding value at or below x = 7.
    // A small slack of 1e-9 is left for rounding.
    const double slack = 1e-9;

    for (const material& m : {steel, polyethylene})
    {
        const std::string n(m.name);
        std::cout << "    " << n << ": x  recoil  spin" << std::endl;

        double prevSpin = 0;
        double minRecoil = 0, xMinRecoil = 0;
        double worstMonotone = 0;
        for (double x = 0.25; x < 7 - 1e-9; x += 0.25)
        {
            const recoil b = impact(m, x);
            std::cout
                << "      " << std::setw(5) << x
                << "  " << std::setw(10) << b.Vst
                << "  " << std::setw(10) << b.spin << std::endl;

            EXPECT_GE(b.Vst, x - 7 - slack) << n << " x = " << x;
            EXPECT_LE(b.Vst, x + slack) << n << " x = " << x;
            EXPECT_GE(b.Vst, -x - slack) << n << " x = " << x;
            EXPECT_GE(b.spin, -5 - slack) << n << " x = " << x;
            EXPECT_LE(b.spin, slack) << n << " x = " << x;

            // Monotone: the spin never becomes less negative with x
            worstMonotone = std::max(worstMonotone, b.spin - prevSpin);
            EXPECT_LE(b.spin, prevSpin + slack) << n << " x = " << x;
            prevSpin = b.spin;

            if (b.Vst < minRecoil)
            {
                minRecoil = b.Vst;
                xMinRecoil = x;
            }
        }

        // Continuity with the sliding regime: the tangential compliance
        // lets the contact slide throughout somewhat below the rigid-body
        // threshold (here from x ~ 6.1), so the last point, 6.75, has the
        // sliding spin already
        const recoil at7 = impact(m, 7);
        EXPECT_NEAR(prevSpin, at7.spin, 1e-6) << n;

        report(n + "_microslipMinRecoil", minRecoil);
        report(n + "_microslipXOfMinRecoil", xMinRecoil);
        report(n + "_microslipWorstSpinIncrease", worstMonotone);
    }
}


// ************************************************************************* //
