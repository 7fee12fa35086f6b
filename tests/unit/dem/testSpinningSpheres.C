/*---------------------------------------------------------------------------*\
  slurryFoam: validation of the tangential contact between two spheres,
  Chung & Ooi (2011) test 7: two identical spheres in head-on impact with
  equal and opposite spins, whose contact points therefore move together:
  no tangential force may arise, the centres gain no tangential velocity
  and the spins are unchanged.  Run in the axis frame and in a rotated
  one, with a control of the same spins (sliding contact) showing that the
  measurement sees a tangential force when there is one
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"

using namespace demTest;

namespace
{

// Test 7 set-up, reference/validation.md section 3.1, status [V] (Kratos +
// pysph agree): R = 0.1 m, each sphere approaching at 0.2 m/s, mu = 0.4,
// e = 0.5; Al alloy (70 GPa, 0.33, 2700) or copper (120 GPa, 0.35, 8900)
const double V = 0.2, R = 0.1, mu = 0.4, eN = 0.5;

struct material { const char* name; double Y, nu, rho; };
const material alAlloy{"Al_alloy", 7.0e10, 0.33, 2700};
const material copper{"copper", 1.2e11, 0.35, 8900};


// From reference/data/chung_ooi_test7.csv, status [C/V] (the exact
// expectation, as in Kratos' benchmark7 paper_data): omega_initial_rad_s;
// the expected V_t_final is 0 and omega_final = omega_initial for every
// row
const double omegaTable[] =
{
    0.17497733, 0.35265396, 0.53589838, 0.72794047, 0.93261532,
    1.15470054, 1.40041508, 1.67819926, 2.00000000, 2.38350719,
    2.85629601, 3.46410162, 4.28901384, 5.49495484, 7.46410162,
    11.34256364, 22.86010461
};


struct outcome
{
    double vt;          // max |tangential centre velocity|/(R omega)
    double dOmega;      // max |omega' - omega|/omega of the two spheres
    double en;          // normal restitution
    double maxFrictionRatio;
    double vtStart;     // |relative tangential velocity| at the start
};


//- Head-on impact along the unit vector n = Q e_z: sphere a above, moving
//  along -n and spinning at omega Q e_y, sphere b below, moving along +n
//  at omega sB Q e_y.  With sB = -1 (test 7) both contact points move at
//  -R omega Q e_x; with sB = +1 (the control) they slide past each other
//  at 2 R omega.
outcome impact
(
    const material& m,
    const double omega,
    const Eigen::Matrix3d& Q,
    const double sB = -1
)
{
    const vec3 n = Q*vec3::UnitZ();
    const vec3 axis = Q*vec3::UnitY();

    const contactLaw l =
        law(tangentialModel::mindlin, dampingModel::viscoelastic);
    const pairCoeffs c = coeffs(m.Y, m.nu, m.Y, m.nu, eN, mu);

    rigidSphere a = rigidSphere::solid(R, m.rho);
    const double tc = hertzContactTime(0.5*a.mass, 0.5*R, c.Ystar, 2*V);
    const double dt = tc/1000;
    const double gap = 5.3*V*dt;

    rigidSphere b = a;
    a.position = (R + 0.5*gap)*n;
    b.position = -(R + 0.5*gap)*n;
    a.velocity = -V*n;
    b.velocity = V*n;
    a.angularVelocity = omega*axis;
    b.angularVelocity = sB*omega*axis;

    twoBodySystem sys(l, c, a, b);
    outcome o;
    o.vtStart = sys.kinematics().tangentialVelocity.norm()/(R*omega);

    const impactSummary r = sys.runImpact(dt, 5*tc);
    EXPECT_TRUE(r.completed) << m.name << " omega = " << omega;

    const rigidSphere& A = sys.sphere();
    const rigidSphere& B = sys.other();
    const vec3 vtA = A.velocity - A.velocity.dot(n)*n;
    const vec3 vtB = B.velocity - B.velocity.dot(n)*n;
    o.vt = std::max(vtA.norm(), vtB.norm())/(R*omega);
    o.dOmega = std::max
    (
        (A.angularVelocity - a.angularVelocity).norm(),
        (B.angularVelocity - b.angularVelocity).norm()
    )/omega;
    o.en = (A.velocity - B.velocity).dot(n)/(2*V);
    o.maxFrictionRatio = r.maxFrictionRatio;
    return o;
}

} // End anonymous namespace


TEST(demChungOoiTest7, equalContactPointVelocitiesGiveNoTangentialForce)
{
    // The contact points move together throughout (the levers of both
    // spheres are R - delta/2 by symmetry), so the tangential force is
    // zero and the expectation is exact: V_t' = 0, omega' = omega
    // (chung_ooi_test7.csv).  In the axis frame the relative tangential
    // velocity is the difference of two identical floating-point numbers
    // and any tangential force means an error in the kinematics (e.g. the
    // sign or lever of the j side in makeKinematics): tolerance 1e-14.  In
    // a rotated frame the same cancellation leaves rounding, ~1e-16 R omega
    // per step, whose tangential impulse stays far below the tolerance
    // 1e-10 of R omega.
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d rotated =
        Eigen::AngleAxisd(0.7, vec3(1, 2, 3).normalized())
        .toRotationMatrix();

    struct frame { const char* name; const Eigen::Matrix3d& Q; double tol; };
    const frame frames[] =
    {
        {"axes", identity, 1e-14},
        {"rotated", rotated, 1e-10}
    };

    for (const material& m : {alAlloy, copper})
    {
        for (const frame& f : frames)
        {
            double worstVt = 0, worstOmega = 0, worstRatio = 0, en = 0;
            for (const double omega : omegaTable)
            {
                const outcome o = impact(m, omega, f.Q);
                worstVt = std::max(worstVt, o.vt);
                worstOmega = std::max(worstOmega, o.dOmega);
                worstRatio = std::max(worstRatio, o.maxFrictionRatio);
                en = o.en;

                EXPECT_LT(o.vtStart, f.tol) << m.name << " " << f.name;
                EXPECT_LT(o.vt, f.tol)
                    << m.name << " " << f.name << " omega = " << omega;
                EXPECT_LT(o.dOmega, f.tol)
                    << m.name << " " << f.name << " omega = " << omega;
                EXPECT_LT(o.maxFrictionRatio, f.tol)
                    << m.name << " " << f.name << " omega = " << omega;
                // The normal impact is unaffected: clipped e = 0.5
                // gives 0.5503 (validation.md 3.4)
                EXPECT_NEAR(o.en, 0.5503, 1e-3) << m.name << " " << f.name;
            }
            const std::string n = std::string(m.name) + "_" + f.name;
            report(n + "_worstTangentialCentreVelocityOverROmega", worstVt);
            report(n + "_worstSpinChangeRel", worstOmega);
            report(n + "_worstFrictionRatio", worstRatio);
            report(n + "_normalRestitution", en);
        }
    }
}


TEST(demChungOoiTest7, controlWithEqualSpinsSlides)
{
    // Control: with equal spins the contact points slide past each other
    // at 2 R omega, and friction must change both the tangential velocity
    // and the spins.  In rigid-body theory the contact would slide
    // throughout only for 2 R omega >= 7 mu (1 + e) V (omega >= 43 rad/s
    // here); for the table's spins it sticks, and the spins would lose
    // 5/7 of their value.  Micro-slip changes that number, so only a
    // substantial effect is asserted: spin change above 1 % of omega,
    // tangential centre velocity above 0.1 % of R omega, and the Coulomb
    // limit reached.
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    for (const material& m : {alAlloy, copper})
    {
        double leastOmega = 1e9, leastVt = 1e9;
        for (const double omega : omegaTable)
        {
            const outcome o = impact(m, omega, identity, 1);
            leastOmega = std::min(leastOmega, o.dOmega);
            leastVt = std::min(leastVt, o.vt);
            // Levers R + gap/2 before contact (gap/R ~ 1e-5)
            EXPECT_NEAR(o.vtStart, 2, 1e-4) << m.name;
            EXPECT_GT(o.dOmega, 0.01) << m.name << " omega = " << omega;
            EXPECT_GT(o.vt, 0.001) << m.name << " omega = " << omega;
            EXPECT_GT(o.maxFrictionRatio, 0.999) << m.name;
        }
        const std::string n(m.name);
        report(n + "_controlLeastSpinChangeRel", leastOmega);
        report(n + "_controlLeastTangentialCentreVelocityOverROmega", leastVt);
    }
}


// ************************************************************************* //
