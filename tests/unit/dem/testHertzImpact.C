/*---------------------------------------------------------------------------*\
  slurryFoam: validation of the Hertz normal contact, Chung & Ooi (2011)
  tests 1 (two identical spheres) and 2 (sphere on a rigid plane), elastic:
  maximum overlap, maximum force and contact duration against the Hertz
  analytical solution, and against the digitised curves of the paper
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"

using namespace demTest;

namespace
{

struct impactCase
{
    const char* name;
    double R, rho, Y, nu;
    bool wall;          // rigid plane, else two identical spheres
    double vRel;        // relative normal approach speed [m/s]

    // From reference/data/hertz_analytic_chung_ooi.csv, status [C]
    // (computed from the Hertz formulas): delta_max_um, F_max_kN,
    // t_contact_us
    double csvDeltaUm, csvForceKN, csvTimeUs;
};

// Materials of Chung & Ooi tests 1 and 2 as listed in
// reference/validation.md section 3.1, status [V] (Yade + Kratos agree)
const impactCase cases[] =
{
    {"test1_glass",     0.01, 2800, 4.8e10, 0.20, false, 20,
     274.113, 10.6969, 40.3395},
    {"test1_limestone", 0.01, 2500, 2.0e10, 0.25, false, 20,
     368.304, 7.10824, 54.201},
    {"test2_Al_alloy",  0.10, 2699, 7.0e10, 0.30, true,  0.2,
     49.7172, 11.3699, 731.657},
    {"test2_Mg_alloy",  0.10, 1800, 4.0e10, 0.35, true,  0.2,
     52.1233, 7.23268, 767.066}
};


impactSummary runCase(const impactCase& c, double& Rstar, double& mstar,
                      double& Ystar)
{
    const contactLaw l = law(tangentialModel::mindlin, dampingModel::none);

    rigidSphere a = rigidSphere::solid(c.R, c.rho);
    Ystar = c.wall
        ? effectiveYoungsModulus(c.Y, c.nu, rigid, 0)
        : effectiveYoungsModulus(c.Y, c.nu, c.Y, c.nu);
    Rstar = c.wall ? c.R : 0.5*c.R;
    mstar = c.wall ? a.mass : 0.5*a.mass;

    const double tc = hertzContactTime(mstar, Rstar, Ystar, c.vRel);
    const double dt = tc/2000;

    // Start with a gap of a few steps so that the start of the contact is
    // found by interpolation as in a real run
    const double gap = 5.3*c.vRel*dt;

    pairCoeffs pc = coeffs
    (
        c.Y, c.nu, c.wall ? rigid : c.Y, c.wall ? 0 : c.nu, 1.0, 0.35
    );

    if (c.wall)
    {
        a.position = vec3(0, 0, c.R + gap);
        a.velocity = vec3(0, 0, -c.vRel);
        twoBodySystem sys(l, pc, a, planeWall(), vec3::Zero());
        return sys.runImpact(dt, 3*tc);
    }

    rigidSphere b = a;
    a.position = vec3(0, 0, c.R + 0.5*gap);
    b.position = vec3(0, 0, -c.R - 0.5*gap);
    a.velocity = vec3(0, 0, -0.5*c.vRel);
    b.velocity = vec3(0, 0, 0.5*c.vRel);
    twoBodySystem sys(l, pc, a, b, vec3::Zero());
    const impactSummary r = sys.runImpact(dt, 3*tc);

    // Elastic and symmetric: momentum conserved, speeds swapped
    EXPECT_NEAR(sys.sphere().velocity.z() + sys.other().velocity.z(), 0,
                1e-12*c.vRel);
    EXPECT_NEAR(sys.sphere().velocity.z()/(0.5*c.vRel), 1, 1e-5);
    return r;
}

} // End anonymous namespace


TEST(demHertzImpact, chungOoiTests1And2MatchHertzWithinOnePercent)
{
    for (const impactCase& c : cases)
    {
        double Rstar, mstar, Ystar;
        const impactSummary r = runCase(c, Rstar, mstar, Ystar);
        ASSERT_TRUE(r.completed) << c.name;

        // Analytical Hertz values from the formulas (validation.md 3.2)
        const double v = c.vRel;
        const double dMax =
            std::pow(15*mstar*v*v/(16*Ystar*std::sqrt(Rstar)), 0.4);
        const double FMax =
            (4.0/3.0)*Ystar*std::sqrt(Rstar)*std::pow(dMax, 1.5);
        // t_c = 2 I delta_max/v, I = (2/5) B(2/5, 1/2) = 1.471638
        const double I = 0.4*std::tgamma(0.4)*std::tgamma(0.5)/std::tgamma(0.9);
        const double tc = 2*I*dMax/v;

        // Our analytical values against the reference table (6 digits)
        EXPECT_LT(relErr(1e6*dMax, c.csvDeltaUm), 2e-5) << c.name;
        EXPECT_LT(relErr(1e-3*FMax, c.csvForceKN), 2e-5) << c.name;
        EXPECT_LT(relErr(1e6*tc, c.csvTimeUs), 2e-5) << c.name;

        const double eD = relErr(r.maxOverlap, dMax);
        const double eF = relErr(r.maxNormalForce, FMax);
        const double eT = relErr(r.duration(), tc);
        const std::string n(c.name);
        report(n + "_maxOverlapRelErr", eD);
        report(n + "_maxForceRelErr", eF);
        report(n + "_contactTimeRelErr", eT);
        EXPECT_LT(eD, 0.01) << c.name;
        EXPECT_LT(eF, 0.01) << c.name;
        EXPECT_LT(eT, 0.01) << c.name;
    }
}


TEST(demHertzImpact, agreesWithDigitisedChungOoiCurves)
{
    // Peak force and end of contact read off the digitised force-time
    // curves, reference/data/chung_ooi_test1.csv and chung_ooi_test2.csv,
    // status [V] as data (Kratos digitisation of the paper's figures;
    // digitisation accuracy unknown): the largest F_kN of the F_vs_time_us
    // series and the last time of that series.
    //   test 1 glass:    10.7039 kN, end 40.4785 us
    //   test 2 Al alloy: 11.3572 kN, end 727.538 us
    // Tolerance 2 %: the digitised points are about 1 % apart in time.
    struct digitised { int index; double FkN, endUs; };
    const digitised refs[] = {{0, 10.7039, 40.4785}, {2, 11.3572, 727.538}};

    for (const digitised& d : refs)
    {
        const impactCase& c = cases[d.index];
        double Rstar, mstar, Ystar;
        const impactSummary r = runCase(c, Rstar, mstar, Ystar);
        ASSERT_TRUE(r.completed);
        const double eF = relErr(1e-3*r.maxNormalForce, d.FkN);
        const double eT = relErr(1e6*r.duration(), d.endUs);
        const std::string n(c.name);
        report(n + "_maxForceRelErrVsDigitised", eF);
        report(n + "_contactTimeRelErrVsDigitised", eT);
        EXPECT_LT(eF, 0.02);
        EXPECT_LT(eT, 0.02);
    }
}


// ************************************************************************* //
