/*---------------------------------------------------------------------------*\
  slurryFoam: validation of the tangential (Mindlin + Coulomb) contact,
  Chung & Ooi (2011) test 4: oblique impact of a sphere on a rigid plane at
  constant speed and varying incidence angle.  In the gross-sliding regime
  the tangential restitution, the spin and the rebound angle are checked
  against the rigid-body closed form; over all angles the trend is checked
  against the digitised curves of the paper
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "twoBodySystem.H"

#include <vector>

using namespace demTest;

namespace
{

// Test 4 set-up, reference/validation.md section 3.1, status [V] (Yade +
// Kratos agree): |v| = 3.9 m/s, R = 2.5 mm, mu = 0.092, e = 0.98, rigid
// plane; spheres of Al oxide (380 GPa, 0.23, 4000) or Al alloy (70 GPa,
// 0.33, 2700)
const double V = 3.9, R = 2.5e-3, mu = 0.092, eN = 0.98;

struct material { const char* name; double Y, nu, rho; };
const material alOxide{"Al_oxide", 3.8e11, 0.23, 4000};
const material alAlloy{"Al_alloy", 7.0e10, 0.33, 2700};


// From reference/data/chung_ooi_test4_sliding_analytic.csv, status [C]
// (rigid-body impulse theory, gross sliding): theta_deg, et_centre,
// omega_abs_rad_s, rebound_angle_contact_deg; rows with sliding_valid yes
const double slidingTable[][4] =
{
    {35, 0.73985, 581.9, 3.658},
    {40, 0.78291, 544.2, 11.62},
    {45, 0.81784, 502.3, 20.3},
    {50, 0.84715, 456.7, 29.49},
    {55, 0.87245, 407.5, 38.89},
    {60, 0.89483, 355.2, 48.16},
    {65, 0.91506, 300.2, 56.96},
    {70, 0.93370, 243, 65.09},
    {75, 0.95119, 183.9, 72.43},
    {80, 0.96788, 123.4, 78.98},
    {85, 0.98406, 61.92, 84.81}
};


// From reference/data/chung_ooi_test4.csv, status [V] as data (Kratos
// developers' digitisation of the Chung & Ooi figures): pairs of
// (incident_angle_deg, value).  et: tangential restitution of the centre;
// omega: post-impact angular velocity in rad/s (negative in Kratos' axes,
// compared by magnitude); rebound: contact-patch rebound angle in deg
// (Al_oxide only; the file omits the identical Al_alloy series).
const double etOxide[][2] =
{
    {5.16832, 0.948105}, {10.1584, 0.686985}, {14.9901, 0.624382},
    {20.0594, 0.616145}, {25.0495, 0.634267}, {30.1188, 0.68369},
    {35.0297, 0.737232}, {40.0198, 0.78089}, {50, 0.84514},
    {59.9802, 0.892916}, {69.9604, 0.931631}, {80.0198, 0.966227},
    {85.0099, 0.982702}
};
const double etAlloy[][2] =
{
    {5.08911, 0.898682}, {10, 0.671334}, {15.0693, 0.61285},
    {20.0594, 0.608731}, {24.9703, 0.633443}, {30.0396, 0.682867},
    {35.0297, 0.736409}, {40.0198, 0.780066}, {49.9208, 0.844316},
    {59.9802, 0.891269}, {70.0396, 0.932455}, {80.099, 0.966227},
    {84.9307, 0.982702}
};
const double omegaOxide[][2] =
{
    {4.95069, -19.2661}, {10.0789, -212.997}, {14.9704, -377.829},
    {19.9408, -510.55}, {24.9112, -599.388}, {29.9606, -616.514},
    {34.931, -582.263}, {39.9803, -544.801}, {50, -457.034},
    {60.0197, -357.492}, {69.9606, -246.177}, {80.0592, -126.3},
    {85.0296, -63.1498}
};
const double omegaAlloy[][2] =
{
    {4.95069, -35.3211}, {9.9211, -223.7}, {14.9704, -389.602},
    {20.0197, -519.113}, {24.9112, -599.388}, {30.0394, -617.584},
    {34.8521, -582.263}, {39.9803, -544.801}, {50, -458.104},
    {60.0197, -358.563}, {69.9606, -245.107}, {80.0592, -125.229},
    {85.0296, -64.2202}
};
const double reboundOxide[][2] =
{
    {4.90098, 3.76133}, {9.95883, -1.55589}, {14.9346, -5.54381},
    {19.9876, -7.53776}, {24.9575, -7.53776}, {29.9217, -3.54985},
    {34.9616, 3.429}, {39.9197, 11.571}, {49.8336, 29.3505},
    {59.9871, 47.7946}, {69.7422, 64.577}, {79.8218, 78.7009},
    {84.7833, 84.5166}
};


struct rebound
{
    double et;          // v_t,out/v_t,in of the centre
    double omega;       // |omega_out| [rad/s]
    double angle;       // contact-point rebound angle [deg]
    double en;          // normal restitution
    double maxFrictionRatio;
};


rebound impact(const material& m, const double thetaDeg)
{
    const double th = thetaDeg*demPi/180;
    const double vt = V*std::sin(th), vn = V*std::cos(th);

    const contactLaw l =
        law(tangentialModel::mindlin, dampingModel::viscoelastic);
    const pairCoeffs c = coeffs(m.Y, m.nu, rigid, 0, eN, mu);

    rigidSphere s = rigidSphere::solid(R, m.rho);
    const double tc = hertzContactTime(s.mass, R, c.Ystar, vn);
    const double dt = tc/1000;
    s.position = vec3(0, 0, R + 2.5*vn*dt);
    s.velocity = vec3(vt, 0, -vn);

    twoBodySystem sys(l, c, s, planeWall());
    const impactSummary r = sys.runImpact(dt, 5*tc);
    EXPECT_TRUE(r.completed) << m.name << " " << thetaDeg;

    const rigidSphere& o = sys.sphere();
    rebound b;
    b.et = o.velocity.x()/vt;
    b.en = o.velocity.z()/vn;
    // Spin about y: friction against +x slip gives omega_y > 0 here
    EXPECT_GE(o.angularVelocity.y(), 0);
    b.omega = std::fabs(o.angularVelocity.y());
    // Contact point velocity v + omega x (-R e_z): x part v_x - R omega_y
    const double vc = o.velocity.x() - R*o.angularVelocity.y();
    b.angle = std::atan2(vc, o.velocity.z())*180/demPi;
    b.maxFrictionRatio = r.maxFrictionRatio;
    return b;
}


//- Normalised L1 error sum|sim - ref| / sum|ref| over a digitised series
template<std::size_t N>
double normalisedL1
(
    const material& m,
    const double (&ref)[N][2],
    double rebound::*q,
    const bool magnitude = false
)
{
    double num = 0, den = 0;
    for (const auto& p : ref)
    {
        const double sim = impact(m, p[0]).*q;
        const double r = magnitude ? std::fabs(p[1]) : p[1];
        num += std::fabs(sim - r);
        den += std::fabs(r);
    }
    return num/den;
}

} // End anonymous namespace


TEST(demObliqueImpact, slidingRegimeMatchesRigidBodyClosedForm)
{
    // Rigid-body theory neglects the finite contact duration and the
    // lever arm R - delta (delta/R ~ 0.3 % at 3.9 m/s); with a normal
    // restitution matched to 0.2 % (clipped e 0.9801 for 0.98) the closed
    // form should hold to ~0.5 %: tolerance 1 % on e_t and |omega|, 0.5
    // degree on the rebound angle.
    for (const material& m : {alOxide, alAlloy})
    {
        double worstEt = 0, worstW = 0, worstA = 0;
        for (const auto& row : slidingTable)
        {
            const double theta = row[0];
            const rebound b = impact(m, theta);

            // The copied table against the closed form (transcription
            // check), then the simulation against the table
            const double th = theta*demPi/180;
            const double k = mu*(1 + eN);
            const double et = 1 - k/std::tan(th);
            const double w = 2.5*k*V*std::cos(th)/R;
            const double ang = std::atan
            (
                (std::sin(th) - 3.5*k*std::cos(th))/(eN*std::cos(th))
            )*180/demPi;
            EXPECT_LT(std::fabs(et - row[1]), 1e-5);
            EXPECT_LT(relErr(w, row[2]), 1e-3);
            EXPECT_LT(std::fabs(ang - row[3]), 0.01);

            worstEt = std::max(worstEt, relErr(b.et, row[1]));
            worstW = std::max(worstW, relErr(b.omega, row[2]));
            worstA = std::max(worstA, std::fabs(b.angle - row[3]));

            EXPECT_LT(relErr(b.et, row[1]), 0.01)
                << m.name << " " << theta;
            EXPECT_LT(relErr(b.omega, row[2]), 0.01)
                << m.name << " " << theta;
            EXPECT_LT(std::fabs(b.angle - row[3]), 0.5)
                << m.name << " " << theta;
            // Gross sliding: the Coulomb limit is reached, never passed
            EXPECT_LE(b.maxFrictionRatio, 1 + 1e-12);
            EXPECT_GT(b.maxFrictionRatio, 0.999);
        }
        const std::string n(m.name);
        report(n + "_slidingEtWorstRelErr", worstEt);
        report(n + "_slidingOmegaWorstRelErr", worstW);
        report(n + "_slidingReboundAngleWorstAbsErrDeg", worstA);
    }
}


TEST(demObliqueImpact, trendMatchesDigitisedChungOoiCurves)
{
    // Kratos' Chung_Ooi_class.py passes a code whose normalised L1 error
    // against the digitised curve is below 10 % (validation.md 3.3, [V]);
    // the curves include the micro-slip regime (small angles), where
    // the result depends on the tangential stiffness model and the
    // digitisation is least accurate.  We use the same 10 % bound.
    struct series
    {
        const char* name;
        double value;
    };
    std::vector<series> errors;

    errors.push_back
    ({"Al_oxide_et", normalisedL1(alOxide, etOxide, &rebound::et)});
    errors.push_back
    ({"Al_alloy_et", normalisedL1(alAlloy, etAlloy, &rebound::et)});
    errors.push_back
    ({
        "Al_oxide_omega",
        normalisedL1(alOxide, omegaOxide, &rebound::omega, true)
    });
    errors.push_back
    ({
        "Al_alloy_omega",
        normalisedL1(alAlloy, omegaAlloy, &rebound::omega, true)
    });
    errors.push_back
    ({
        "Al_oxide_reboundAngle",
        normalisedL1(alOxide, reboundOxide, &rebound::angle)
    });

    for (const series& s : errors)
    {
        report(std::string(s.name) + "_normalisedL1VsDigitised", s.value);
        EXPECT_LT(s.value, 0.10) << s.name;
    }

    // Trend: e_t has its minimum at a moderate angle (~20 degrees) and
    // |omega| its maximum near 30 degrees, as in the paper's figures
    double etMin = 10, thEtMin = 0, wMax = 0, thWMax = 0;
    for (double th = 5; th <= 85; th += 2.5)
    {
        const rebound b = impact(alOxide, th);
        if (b.et < etMin) { etMin = b.et; thEtMin = th; }
        if (b.omega > wMax) { wMax = b.omega; thWMax = th; }
    }
    report("Al_oxide_angleOfMinimumEt", thEtMin);
    report("Al_oxide_angleOfMaximumOmega", thWMax);
    EXPECT_GE(thEtMin, 12.5);
    EXPECT_LE(thEtMin, 27.5);
    EXPECT_GE(thWMax, 25);
    EXPECT_LE(thWMax, 35);
}


// ************************************************************************* //
