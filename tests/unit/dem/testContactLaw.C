/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the contact formulas and of pairForce
  (effective properties, damping ratio, time scales, Coulomb limit,
  tangential-history rotation, rolling spring)
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "rigidBodies.H"

#include <random>

using namespace demTest;

// * * * * * * * * * * * * * * * Reference data  * * * * * * * * * * * * * //

namespace
{

// From reference/data/hertz_analytic_chung_ooi.csv, status [C] (computed
// from the Hertz formulas by the reference's author; rigid wall = infinite
// E, R and mass).  Columns used: R_m, rho, E, nu, partner (sphere: two
// identical spheres; wall: rigid plane), R_star, E_star, m_star,
// t_contact_us, t_Rayleigh_us.
struct hertzRow
{
    const char* name;
    double R, rho, E, nu;
    bool wall;
    double v, Rstar, Estar, mstar;
    double deltaMaxUm, FmaxKN, tcUs, tRUs;
};

const hertzRow hertzTable[] =
{
    {"Test1_glass", 0.01, 2800, 4.8e10, 0.2, false, 20,
     0.005, 2.5e10, 0.00586431, 274.113, 10.6969, 40.3395, 12.9284},
    {"Test1_limestone", 0.01, 2500, 2e10, 0.25, false, 20,
     0.005, 1.06667e10, 0.00523599, 368.304, 7.10824, 54.201, 19.1438},
    {"Test2_Al_alloy", 0.1, 2699, 7e10, 0.3, true, 0.2,
     0.1, 7.69231e10, 11.3055, 49.7172, 11.3699, 731.657, 107.473},
    {"Test2_Mg_alloy", 0.1, 1800, 4e10, 0.35, true, 0.2,
     0.1, 4.5584e10, 7.53982, 52.1233, 7.23268, 767.066, 117.284},
    {"Test3_Al_oxide", 0.0025, 4000, 3.8e11, 0.23, true, 3.9,
     0.0025, 4.01225e11, 0.000261799, 8.08881, 0.615352, 6.10451, 1.3826},
    {"Test4_Al_alloy", 0.0025, 2700, 7e10, 0.33, true, 3.9,
     0.0025, 7.85546e10, 0.000176715, 13.2707, 0.253174, 10.0152, 2.70385},
    {"Test7_copper", 0.1, 8900, 1.2e11, 0.35, false, 0.4,
     0.05, 6.83761e10, 18.6401, 127.309, 29.2832, 936.766, 150.569},
};

// From reference/data/restitution_vs_damping_hertz.csv, status [C]:
// columns e_input, abs_beta
const double betaTable[][2] =
{
    {0.1, 0.5912}, {0.2, 0.4559}, {0.3, 0.3579}, {0.4, 0.28},
    {0.5, 0.2155}, {0.6, 0.1605}, {0.7, 0.1128}, {0.8, 0.07085},
    {0.9, 0.03352}, {0.95, 0.01632}, {0.98, 0.006431}
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

TEST(demFormulas, effectivePropertiesAndTimeScalesMatchReferenceTable)
{
    double worst = 0;
    for (const hertzRow& r : hertzTable)
    {
        const double m = (4.0/3.0)*demPi*r.R*r.R*r.R*r.rho;
        const double Rstar = r.wall ? effectiveRadius(r.R, rigid)
                                    : effectiveRadius(r.R, r.R);
        const double mstar = r.wall ? effectiveMass(m, rigid)
                                    : effectiveMass(m, m);
        const double Estar =
            r.wall
          ? effectiveYoungsModulus(r.E, r.nu, rigid, 0)
          : effectiveYoungsModulus(r.E, r.nu, r.E, r.nu);

        const double errs[] =
        {
            relErr(Rstar, r.Rstar),
            relErr(Estar, r.Estar),
            relErr(mstar, r.mstar),
            relErr(1e6*hertzMaxOverlap(mstar, Rstar, Estar, r.v), r.deltaMaxUm),
            relErr(1e-3*hertzMaxForce(mstar, Rstar, Estar, r.v), r.FmaxKN),
            relErr(1e6*hertzContactTime(mstar, Rstar, Estar, r.v), r.tcUs),
            relErr
            (
                1e6*rayleighTimeStep(r.R, r.rho, shearModulus(r.E, r.nu), r.nu),
                r.tRUs
            )
        };
        for (const double e : errs)
        {
            // The table has 6 significant digits
            EXPECT_LT(e, 2e-5) << r.name;
            worst = std::max(worst, e);
        }
    }
    report("worstRelErrorVsHertzAnalyticCsv", worst);
}


TEST(demFormulas, shearModulusIsStandardForm)
{
    // 1/G* = (2-nu1)/G1 + (2-nu2)/G2 (validation.md 3.2, Yade form)
    const double Y1 = 7e10, nu1 = 0.33, Y2 = 3.8e11, nu2 = 0.23;
    const double G1 = shearModulus(Y1, nu1), G2 = shearModulus(Y2, nu2);
    const double expected = 1/((2 - nu1)/G1 + (2 - nu2)/G2);
    EXPECT_NEAR(effectiveShearModulus(Y1, nu1, Y2, nu2)/expected, 1, 1e-14);

    // A rigid partner contributes nothing
    EXPECT_NEAR
    (
        effectiveShearModulus(Y1, nu1, rigid, 0)*(2 - nu1)/G1, 1, 1e-14
    );
    EXPECT_DOUBLE_EQ(effectiveRadius(0.1, rigid), 0.1);
}


TEST(demFormulas, dampingRatioMatchesReferenceTable)
{
    EXPECT_EQ(dampingBeta(1.0), 0.0);
    double worst = 0;
    for (const auto& row : betaTable)
    {
        const double b = dampingBeta(row[0]);
        EXPECT_LT(b, 0);
        // 4 significant digits in the table
        EXPECT_LT(relErr(-b, row[1]), 1e-3) << "e = " << row[0];
        worst = std::max(worst, relErr(-b, row[1]));
    }
    report("worstRelErrorBetaVsCsv", worst);
}


TEST(demPairForce, normalForceIsHertzPlusDamping)
{
    const pairCoeffs c = coeffs(1e7, 0.3, 1e7, 0.3, 0.5, 0.5);
    const double Rstar = 0.005, mstar = 0.01, delta = 1e-5;

    contactKinematics k;
    k.normal = vec3(0, 0, 1);
    k.overlap = delta;
    k.normalVelocity = -0.3;

    contactHistory h;
    const contactForce elastic = pairForce
    (
        law(tangentialModel::none, dampingModel::none), c, Rstar, mstar,
        k, 1e-6, h
    );
    const double FHertz =
        (4.0/3.0)*c.Ystar*std::sqrt(Rstar)*std::pow(delta, 1.5);
    EXPECT_NEAR(elastic.normalForce/FHertz, 1, 1e-13);
    EXPECT_NEAR(elastic.force.z()/FHertz, 1, 1e-13);

    const contactForce damped = pairForce
    (
        law(tangentialModel::none, dampingModel::viscoelastic), c, Rstar,
        mstar, k, 1e-6, h
    );
    const double Sn = 2*c.Ystar*std::sqrt(Rstar*delta);
    const double gammaN =
        2*std::sqrt(5.0/6.0)*std::fabs(c.beta)*std::sqrt(Sn*mstar);
    EXPECT_NEAR(damped.normalForce/(FHertz + 0.3*gammaN), 1, 1e-13);

    // Separating fast: attractive total force, clipped unless allowed
    k.normalVelocity = 30;
    const contactLaw clipping = law
    (
        tangentialModel::none, dampingModel::viscoelastic,
        rollingModel::none, false
    );
    contactLaw attracting = clipping;
    attracting.allowAttraction = true;
    const contactForce clipped =
        pairForce(clipping, c, Rstar, mstar, k, 1e-6, h);
    EXPECT_EQ(clipped.normalForce, 0.0);
    const contactForce attractive =
        pairForce(attracting, c, Rstar, mstar, k, 1e-6, h);
    EXPECT_NEAR(attractive.normalForce/(FHertz - 30*gammaN), 1, 1e-12);
    EXPECT_LT(attractive.normalForce, 0);

    // No overlap: no force, history reset
    h.tangentialOverlap = vec3(1, 0, 0);
    k.overlap = -1e-9;
    const contactForce none = pairForce
    (
        law(tangentialModel::mindlin, dampingModel::viscoelastic), c,
        Rstar, mstar, k, 1e-6, h
    );
    EXPECT_EQ(none.force.norm(), 0.0);
    EXPECT_EQ(h.tangentialOverlap.norm(), 0.0);
}


TEST(demPairForce, coulombLimitNeverExceeded)
{
    // Random walk of a contact: overlap, normal direction, relative
    // velocities and spins all change every step; |F_t| <= mu |F_n| must
    // hold at every step, with and without attraction, and the limit
    // must actually be reached (else the test would prove nothing).
    const pairCoeffs c = coeffs(1e7, 0.3, 2e11, 0.3, 0.3, 0.4, 0.1);
    const double Rstar = 0.002, mstar = 1e-4, dt = 2e-6;

    for (const bool attraction : {false, true})
    {
        const contactLaw l = law
        (
            tangentialModel::mindlin, dampingModel::viscoelastic,
            rollingModel::epsd, attraction
        );
        std::mt19937 gen(12345);
        std::uniform_real_distribution<double> u(-1, 1);

        contactHistory h;
        vec3 n(0, 0, 1);
        double worstRatio = 0;
        double worstRolling = 0;
        int nSliding = 0;
        const int nSteps = 20000;

        for (int s = 0; s < nSteps; ++s)
        {
            n = (n + 0.05*vec3(u(gen), u(gen), u(gen))).normalized();
            contactKinematics k;
            k.normal = n;
            k.overlap = 2e-5*(1.05 + u(gen));
            k.normalVelocity = 0.2*u(gen);
            const vec3 v(u(gen), u(gen), u(gen));
            k.tangentialVelocity = 0.5*(v - v.dot(n)*n);
            k.relativeAngularVelocity = 300*vec3(u(gen), u(gen), u(gen));
            k.leverI = 0.002;

            const contactForce f = pairForce(l, c, Rstar, mstar, k, dt, h);
            const double FtMax = c.friction*std::fabs(f.normalForce);
            const double MrMax =
                c.rollingFriction*Rstar*std::fabs(f.normalForce);
            if (FtMax > 0)
            {
                worstRatio =
                    std::max(worstRatio, f.tangentialForce.norm()/FtMax);
            }
            else
            {
                EXPECT_EQ(f.tangentialForce.norm(), 0.0);
            }
            if (MrMax > 0)
            {
                worstRolling =
                    std::max(worstRolling, f.rollingTorque.norm()/MrMax);
            }
            nSliding += f.sliding;

            // Forces stay tangential / torques stay in the tangent plane
            EXPECT_LT(std::fabs(f.tangentialForce.dot(n)), 1e-12*(1 + FtMax));
            EXPECT_LT(std::fabs(h.tangentialOverlap.dot(n)), 1e-15);
        }

        report
        (
            std::string("maxFtOverMuFn_attraction")
          + (attraction ? "On" : "Off"),
            worstRatio
        );
        EXPECT_LE(worstRatio, 1 + 1e-12);
        EXPECT_LE(worstRolling, 1 + 1e-12);
        EXPECT_GT(worstRatio, 0.999);
        EXPECT_GT(nSliding, nSteps/100);
        EXPECT_LT(nSliding, nSteps);
    }
}


TEST(demPairForce, historyRotationKeepsMagnitudeAndIsTangent)
{
    // rotateIntoPlane on its own
    const vec3 n = vec3(1, 2, 2).normalized();
    const vec3 v(0.3, -1, 0.7);
    const vec3 r = rotateIntoPlane(v, n);
    EXPECT_NEAR(r.norm(), v.norm(), 1e-15);
    EXPECT_LT(std::fabs(r.dot(n)), 1e-15);
    EXPECT_EQ(rotateIntoPlane(vec3::Zero(), n).norm(), 0.0);
    EXPECT_EQ(rotateIntoPlane(2*n, n).norm(), 0.0);

    // In pairForce: a stored overlap tangent to the old normal (0 0 1),
    // the contact rotated by 10 degrees, no new sliding (dt = 0, high mu)
    const pairCoeffs c = coeffs(1e7, 0.3, 1e7, 0.3, 0.5, 1e6);
    contactHistory h;
    h.tangentialOverlap = vec3(3e-7, -4e-7, 0);
    const double before = h.tangentialOverlap.norm();

    const double a = 10*demPi/180;
    contactKinematics k;
    k.normal = vec3(std::sin(a), 0, std::cos(a));
    k.overlap = 1e-5;
    const contactForce f = pairForce
    (
        law(tangentialModel::mindlin, dampingModel::viscoelastic),
        c, 0.005, 0.01, k, 0, h
    );
    const double relMag = relErr(h.tangentialOverlap.norm(), before);
    const double cosine =
        std::fabs(h.tangentialOverlap.dot(k.normal))/before;
    report("historyMagnitudeRelChange", relMag);
    report("historyNormalComponentOverMagnitude", cosine);
    EXPECT_LT(relMag, 1e-14);
    EXPECT_LT(cosine, 1e-14);
    EXPECT_FALSE(f.sliding);

    // The force is the spring force of the rotated overlap
    const double kt = 8*c.Gstar*std::sqrt(0.005*1e-5);
    EXPECT_LT((f.tangentialForce + kt*h.tangentialOverlap).norm(), 1e-12);
}


TEST(demPairForce, slidingTruncatesStoredOverlap)
{
    const pairCoeffs c = coeffs(1e7, 0.3, 1e7, 0.3, 1.0, 0.3);
    contactHistory h;
    contactKinematics k;
    k.normal = vec3(0, 0, 1);
    k.overlap = 1e-5;
    k.tangentialVelocity = vec3(1, 0, 0);
    const double Rstar = 0.005;
    const contactForce f = pairForce
    (
        law(tangentialModel::mindlin, dampingModel::none), c, Rstar, 0.01,
        k, 1e-3, h
    );
    EXPECT_TRUE(f.sliding);
    const double kt = 8*c.Gstar*std::sqrt(Rstar*1e-5);
    EXPECT_NEAR(kt*h.tangentialOverlap.norm()/(0.3*f.normalForce), 1, 1e-13);
    EXPECT_NEAR(f.tangentialForce.norm()/(0.3*f.normalForce), 1, 1e-13);
    EXPECT_LT(f.tangentialForce.x(), 0);
}


TEST(demPairForce, epsdSpringWindsUpToTheLimit)
{
    const pairCoeffs c = coeffs(1e7, 0.3, 2e11, 0.3, 1.0, 0.5, 0.05);
    const double Rstar = 0.01, dt = 1e-6, delta = 2e-5;
    contactKinematics k;
    k.normal = vec3(0, 0, 1);
    k.overlap = delta;
    k.relativeAngularVelocity = vec3(0, 10, 3);   // z part: twist, ignored
    k.leverI = Rstar;

    const contactLaw l = law
    (
        tangentialModel::mindlin, dampingModel::none, rollingModel::epsd
    );
    const double kt = 8*c.Gstar*std::sqrt(Rstar*delta);
    const double kr = kt*Rstar*Rstar;
    contactHistory h;
    contactForce f = pairForce(l, c, Rstar, 1, k, dt, h);
    EXPECT_NEAR(f.rollingTorque.y()/(-kr*10*dt), 1, 1e-13);
    EXPECT_EQ(f.rollingTorque.z(), 0.0);
    // The rolling torque is part of the torque on i, its opposite on j
    EXPECT_LT((f.torqueI - f.rollingTorque).norm(), 1e-15);
    EXPECT_LT((f.torqueJ + f.rollingTorque).norm(), 1e-15);

    const double MrMax = 0.05*Rstar*f.normalForce;
    for (int i = 0; i < 100000; ++i)
    {
        f = pairForce(l, c, Rstar, 1, k, dt, h);
    }
    EXPECT_NEAR(f.rollingTorque.norm()/MrMax, 1, 1e-13);
    EXPECT_LT(f.rollingTorque.y(), 0);

    // Constant torque: fully mobilised at once
    const contactLaw lc = law
    (
        tangentialModel::mindlin, dampingModel::none,
        rollingModel::constantTorque
    );
    contactHistory h2;
    f = pairForce(lc, c, Rstar, 1, k, dt, h2);
    EXPECT_NEAR(f.rollingTorque.y()/(-MrMax), 1, 1e-13);
}


TEST(demPairForce, torquesFromTangentialForceBalance)
{
    // Sphere-sphere contact with spin: the pair's total angular momentum
    // change about the contact point must vanish (torques are r x F with
    // opposite forces at the same point), here with rolling off
    const pairCoeffs c = coeffs(1e7, 0.3, 1e7, 0.3, 0.5, 0.5);
    rigidSphere a = rigidSphere::solid(0.01, 2800, vec3(0, 0, 0.0199));
    rigidSphere b = rigidSphere::solid(0.02, 2800, vec3(0, 0, -0.0100));
    a.velocity = vec3(0.3, 0.1, -0.2);
    a.angularVelocity = vec3(5, -3, 1);
    b.angularVelocity = vec3(-2, 7, 0);
    const contactKinematics k = sphereSphereKinematics(a, b);
    ASSERT_GT(k.overlap, 0);
    contactHistory h;
    const contactForce f = pairForce
    (
        law(tangentialModel::mindlin, dampingModel::viscoelastic), c,
        effectiveRadius(a.radius, b.radius), effectiveMass(a.mass, b.mass),
        k, 1e-5, h
    );
    ASSERT_GT(f.tangentialForce.norm(), 0);
    const vec3 xc = a.position - k.leverI*k.normal;
    EXPECT_LT((xc - (b.position + k.leverJ*k.normal)).norm(), 1e-15);
    // Angular momentum about the origin: sum of r x F + torques
    const vec3 total =
        a.position.cross(f.force) + f.torqueI
      + b.position.cross(-f.force) + f.torqueJ;
    EXPECT_LT(total.norm(), 1e-12*f.force.norm());
}


// ************************************************************************* //
