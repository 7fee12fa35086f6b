/*---------------------------------------------------------------------------*\
  slurryFoam: validation of the viscoelastic damping: the restitution
  coefficient of a normal impact on a rigid plane against the input e,
  with the attractive normal force allowed (exact recovery) and clipped at
  zero (against the reference table)
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"
#include "restitutionCalibration.H"

using namespace demTest;

namespace
{

// From reference/data/restitution_vs_damping_hertz.csv, status [C]
// (RK4 integration of the dimensionless damped Hertz oscillator by the
// reference's author).  Header: e_input, abs_beta,
// e_out_EDEMform_no_clip, e_out_EDEMform_clipped, ...; the columns used
// here are e_input and e_out_EDEMform_clipped (the EDEM / Tsuji damping
// 2 sqrt(5/6) beta sqrt(S_n m*), with attractive force clipped at zero).
const double clippedTable[][2] =
{
    {0.1, 0.2527}, {0.2, 0.3249}, {0.3, 0.3971}, {0.4, 0.472},
    {0.5, 0.5503}, {0.6, 0.6323}, {0.7, 0.7182}, {0.8, 0.8081},
    {0.9, 0.902}
};


//- Restitution of a Chung & Ooi test 3 impact (Al oxide sphere, R 2.5 mm,
//  on a rigid plane at 3.9 m/s; validation.md 3.1, status [V])
double restitution(const double e, const bool allowAttraction, double& tc)
{
    const double R = 2.5e-3, rho = 4000, Y = 3.8e11, nu = 0.23, v = 3.9;
    const contactLaw l = law
    (
        tangentialModel::none, dampingModel::viscoelastic,
        rollingModel::none, allowAttraction
    );
    const pairCoeffs c = coeffs(Y, nu, rigid, 0, e, 0);

    rigidSphere s = rigidSphere::solid(R, rho);
    tc = hertzContactTime(s.mass, R, c.Ystar, v);
    const double dt = tc/2000;
    s.position = vec3(0, 0, R + 2.5*v*dt);
    s.velocity = vec3(0, 0, -v);

    twoBodySystem sys(l, c, s, planeWall());
    const impactSummary r = sys.runImpact(dt, 5*tc);
    EXPECT_TRUE(r.completed);
    return sys.sphere().velocity.z()/v;
}

} // End anonymous namespace


TEST(demRestitution, inputRecoveredWithAttraction)
{
    double worstRel = 0, worstAbs = 0;
    for (int i = 1; i <= 9; ++i)
    {
        const double e = 0.1*i;
        double tc;
        const double eOut = restitution(e, true, tc);
        worstRel = std::max(worstRel, relErr(eOut, e));
        worstAbs = std::max(worstAbs, std::fabs(eOut - e));
        std::cout << "    e_in " << e << "  e_out " << eOut << std::endl;
        EXPECT_LT(relErr(eOut, e), 0.01) << "e = " << e;
        // The damping form is exact for Hertz contacts (validation.md
        // 3.4 recommends asserting e_out = e_in to 1e-3): only the time
        // step error remains (damping evaluated with the half-step
        // velocity, first order in dt)
        EXPECT_LT(std::fabs(eOut - e), 1e-3) << "e = " << e;
    }
    report("worstRelErrorRestitutionAttractionAllowed", worstRel);
    report("worstAbsErrorRestitutionAttractionAllowed", worstAbs);
}


TEST(demRestitution, clippedForceMatchesReferenceTable)
{
    double worst = 0;
    for (const auto& row : clippedTable)
    {
        double tc;
        const double eOut = restitution(row[0], false, tc);
        const double err = std::fabs(eOut - row[1]);
        worst = std::max(worst, err);
        std::cout << "    e_in " << row[0] << "  e_out " << eOut
                  << "  table " << row[1] << std::endl;
        // The table has 4 digits: allow 1e-3 (time step and rounding)
        EXPECT_LT(err, 1e-3) << "e = " << row[0];
        EXPECT_GT(eOut, row[0]);
    }
    report("worstAbsErrorClippedRestitutionVsCsv", worst);
}


TEST(demRestitution, independentOfImpactSpeed)
{
    // Hertzian damping in this form gives a speed-independent e: compare
    // the clipped e = 0.3 result at 3.9 m/s with one at 0.39 m/s
    const double R = 2.5e-3, rho = 4000, Y = 3.8e11, nu = 0.23;
    const contactLaw l = law(tangentialModel::none, dampingModel::viscoelastic);
    const pairCoeffs c = coeffs(Y, nu, rigid, 0, 0.3, 0);
    double eAt[2];
    const double speeds[2] = {3.9, 0.39};
    for (int k = 0; k < 2; ++k)
    {
        rigidSphere s = rigidSphere::solid(R, rho);
        const double tc = hertzContactTime(s.mass, R, c.Ystar, speeds[k]);
        const double dt = tc/2000;
        s.position = vec3(0, 0, R + 1.5*speeds[k]*dt);
        s.velocity = vec3(0, 0, -speeds[k]);
        twoBodySystem sys(l, c, s, planeWall());
        ASSERT_TRUE(sys.runImpact(dt, 5*tc).completed);
        eAt[k] = sys.sphere().velocity.z()/speeds[k];
    }
    report("restitutionSpeedDependence", std::fabs(eAt[0] - eAt[1]));
    EXPECT_LT(std::fabs(eAt[0] - eAt[1]), 2e-4);
}


TEST(demRestitution, calibratedClippedForceReturnsTheInputInPairAndWallContacts)
{
    // calibrateRestitution (the default with allowAttraction false): the
    // beta of restitutionCalibration.H makes the clipped contact return
    // the input e, to 0.5 %, for e from 0.05 to 0.95, against a rigid
    // plane and between two unequal spheres, at two impact speeds
    const double Y = 3.8e11, nu = 0.23, rho = 4000;
    const contactLaw l = law
    (
        tangentialModel::none, dampingModel::viscoelastic,
        rollingModel::none, false
    );
    double worst = 0;
    for (int i = 1; i <= 19; ++i)
    {
        const double e = 0.05*i;
        for (const bool pair : {false, true})
        {
            for (const double v : {3.9, 0.2})
            {
                pairCoeffs c = pair
                  ? coeffs(Y, nu, Y, nu, e, 0) : coeffs(Y, nu, rigid, 0, e, 0);
                c.beta = clippedDampingBeta(e);

                rigidSphere a = rigidSphere::solid(2.5e-3, rho);
                rigidSphere b = rigidSphere::solid(4e-3, rho);
                const double mstar = pair ? a.mass*b.mass/(a.mass + b.mass) : a.mass;
                const double Rstar = pair ? 2.5e-3*4e-3/6.5e-3 : 2.5e-3;
                const double tc = hertzContactTime(mstar, Rstar, c.Ystar, v);
                const double dt = tc/4000;
                a.position = vec3(0, 0, 2.5e-3 + 2.5*v*dt);
                a.velocity = vec3(0, 0, -v);
                b.position = vec3(0, 0, -4e-3);
                double eOut = 0;
                if (pair)
                {
                    twoBodySystem sys(l, c, a, b);
                    ASSERT_TRUE(sys.runImpact(dt, 5*tc).completed);
                    eOut =
                        (sys.sphere().velocity.z() - sys.other().velocity.z())/v;
                }
                else
                {
                    twoBodySystem sys(l, c, a, planeWall());
                    ASSERT_TRUE(sys.runImpact(dt, 5*tc).completed);
                    eOut = sys.sphere().velocity.z()/v;
                }
                worst = std::max(worst, relErr(eOut, e));
                EXPECT_LT(relErr(eOut, e), 0.005)
                    << (pair ? "pair" : "wall") << " e = " << e << " v = " << v
                    << ": measured " << eOut;
            }
        }
    }
    report("worstRelErrorCalibratedClippedRestitution", worst);
}


TEST(demRestitution, calibrationInvertsTheClippedRelation)
{
    // The clipped relation of the reference table, and its inverse
    for (const auto& row : clippedTable)
    {
        EXPECT_NEAR(clippedRestitution(dampingBeta(row[0])), row[1], 1e-4)
            << "e = " << row[0];
        EXPECT_NEAR(clippedRestitution(clippedDampingBeta(row[0])), row[0], 1e-6);
        EXPECT_LT(clippedDampingBeta(row[0]), dampingBeta(row[0]));
    }
    EXPECT_EQ(clippedDampingBeta(1), 0);
}


// ************************************************************************* //
