/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the settling velocities: single-sphere terminal
  velocities against reference/data/terminal_velocity_examples.csv and the
  closed forms, power-law liquids, the Richardson-Zaki exponents against
  reference/data/difelice_chi_richardson_zaki.csv, and hindered settling
  with Di Felice drag against Richardson-Zaki
\*---------------------------------------------------------------------------*/

#include "couplingTestTools.H"
#include "couplingReferenceData.H"
#include "settlingVelocity.H"
#include "DiFeliceDragFormula.H"
#include "rheologyModel.H"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace Foam::slurry;
using namespace Foam::slurry::settling;
using slurryTest::buildDrag;
using slurryTest::csvRows;
using slurryTest::halfUlp;
using slurryTest::toDouble;

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double g = 9.81;      // as in the reference table

struct sphereCase
{
    std::string name;
    double d, rhoP, rhoF, mu;
};

//- The cases of terminal_velocity_examples.csv
std::vector<sphereCase> tableCases()
{
    std::vector<sphereCase> cases;
    for (const auto& row : csvRows(slurryTest::terminalVelocityCsv()))
    {
        cases.push_back
        (
            {row[0], toDouble(row[1]), toDouble(row[2]), toDouble(row[3]),
             toDouble(row[4])}
        );
    }
    return cases;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Terminal velocity * * * * * * * * * * * * * * //

TEST(settling, terminalVelocityAgainstTable)
{
    // Columns: case,d_m,rho_p,rho_f,mu_Pa_s,Ar,Re_t_Dallavalle,
    // v_t_Dallavalle_m_s,v_t_Stokes_m_s,Re_Stokes.  The table is rounded
    // to 4-5 significant figures: agreement to half a unit of the last
    // printed digit is all it supports.
    auto diFelice = buildDrag("dragModel DiFelice;");
    auto stokes = buildDrag("dragModel Stokes;");

    const auto rows = csvRows(slurryTest::terminalVelocityCsv());
    ASSERT_EQ(rows.size(), 6u);

    std::printf("  %-44s %10s %10s %10s %8s\n",
        "case", "v_t [m/s]", "table", "Re_t", "rel.dev");
    for (const auto& row : rows)
    {
        const double d = toDouble(row[1]);
        const double rhoP = toDouble(row[2]);
        const double rhoF = toDouble(row[3]);
        const double mu = toDouble(row[4]);

        EXPECT_NEAR(archimedesNumber(d, rhoP, rhoF, mu, g), toDouble(row[5]),
            halfUlp(row[5])) << row[0];

        const terminalResult t =
            terminalVelocity(*diFelice, d, rhoP, rhoF, mu, g);
        EXPECT_NEAR(t.u, toDouble(row[7]), halfUlp(row[7])) << row[0];
        EXPECT_NEAR(t.Re, toDouble(row[6]), halfUlp(row[6])) << row[0];

        // The root finder against the closed form, to round-off
        EXPECT_REL(t.u, dallavalleTerminalVelocity(d, rhoP, rhoF, mu, g), 1e-12)
            << row[0];
        EXPECT_REL(t.Cd, dallavalleCd(t.Re), 1e-12) << row[0];
        EXPECT_LT(t.evaluations, 60) << row[0];

        const terminalResult s = terminalVelocity(*stokes, d, rhoP, rhoF, mu, g);
        EXPECT_NEAR(s.u, toDouble(row[8]), halfUlp(row[8])) << row[0];
        EXPECT_NEAR(s.Re, toDouble(row[9]), halfUlp(row[9])) << row[0];
        EXPECT_REL(s.u, stokesTerminalVelocity(d, rhoP, rhoF, mu, g), 1e-12);

        std::printf("  %-44s %10.6g %10s %10.5g %8.1e\n", row[0].c_str(),
            t.u, row[7].c_str(), t.Re, t.u/toDouble(row[7]) - 1);
    }
}


TEST(settling, dallavalleIsFourPercentAboveStokesAtLowRe)
{
    // Cd -> 23.04/Re: v_t/v_Stokes -> 24/23.04 = 1.0417 (validation.md 5)
    auto drag = buildDrag("dragModel DiFelice;");
    const double d = 1e-6, rhoP = 2500, rhoF = 1000, mu = 1e-3;
    const terminalResult t = terminalVelocity(*drag, d, rhoP, rhoF, mu, g);
    const double ratio = t.u/stokesTerminalVelocity(d, rhoP, rhoF, mu, g);
    std::printf("  Re_t = %.3g: v_Dallavalle/v_Stokes = %.5f\n", t.Re, ratio);
    EXPECT_LT(t.Re, 1e-5);
    EXPECT_NEAR(ratio, 24/23.04, 1e-3);
}


TEST(settling, risingAndNeutrallyBuoyant)
{
    auto drag = buildDrag("dragModel DiFelice;");
    const terminalResult sink = terminalVelocity(*drag, 1e-3, 1300, 1000, 1e-3, g);
    const terminalResult rise = terminalVelocity(*drag, 1e-3, 700, 1000, 1e-3, g);
    EXPECT_REL(rise.u, sink.u, 1e-12);

    const terminalResult still = terminalVelocity(*drag, 1e-3, 1000, 1000, 1e-3, g);
    EXPECT_EQ(still.u, 0);
}


// * * * * * * * * * * * * * * Power-law liquid  * * * * * * * * * * * * * * //

TEST(settling, powerLawWithNEqualOneIsNewtonian)
{
    auto drag = buildDrag("dragModel DiFelice;");
    for (const sphereCase& c : tableCases())
    {
        const terminalResult N =
            terminalVelocity(*drag, c.d, c.rhoP, c.rhoF, c.mu, g);
        const terminalResult P =
            terminalVelocityPowerLaw(*drag, c.d, c.rhoP, c.rhoF, c.mu, 1, g);
        EXPECT_REL(P.u, N.u, 1e-12) << c.name;
        EXPECT_REL(P.mu, c.mu, 1e-15) << c.name;
    }
}


TEST(settling, powerLawStokesAnalytic)
{
    // Stokes drag with mu_app = K (u/d)^(n-1): 3 pi K d^(2-n) u^n = W,
    // u = (W/(3 pi K d^(2-n)))^(1/n)
    auto drag = buildDrag("dragModel Stokes;");
    const double d = 4e-4, rhoP = 2800, rhoF = 1200;
    const double W = pi*d*d*d/6*(rhoP - rhoF)*g;
    for (const double n : {0.132, 0.3, 0.6, 1.0, 1.4})
    {
        const double K = 0.05;
        const terminalResult t =
            terminalVelocityPowerLaw(*drag, d, rhoP, rhoF, K, n, g);
        const double exact = std::pow(W/(3*pi*K*std::pow(d, 2 - n)), 1/n);
        EXPECT_REL(t.u, exact, 1e-11) << "n = " << n;
        EXPECT_REL(t.gammaDot, exact/d, 1e-11) << "n = " << n;
        EXPECT_REL(t.mu, K*std::pow(exact/d, n - 1), 1e-10) << "n = " << n;
    }
}


TEST(settling, powerLawDiFeliceBalance)
{
    // At the solution 1/2 Cd(Re) rhoF A u^2 = W with the power-law
    // Reynolds number Re = rhoF u^(2-n) d^n / K (gammaDot_char = u/d)
    auto drag = buildDrag("dragModel DiFelice;");
    const double d = 4e-4, rhoP = 2800;     // the paper's grains

    std::printf("  %6s %6s %6s %12s %12s %10s %12s\n",
        "rhoF", "K", "n", "u [m/s]", "mu_app", "Re", "u_Newt(K)");
    for
    (
        const auto& c :
        {
            std::vector<double>{1000, 1e-3, 1},
            std::vector<double>{1200, 0.05, 0.6},
            std::vector<double>{1300, 0.5, 0.4},
            std::vector<double>{1300, 1.49, 0.132}
        }
    )
    {
        const double rhoF = c[0], K = c[1], n = c[2];
        const terminalResult t =
            terminalVelocityPowerLaw(*drag, d, rhoP, rhoF, K, n, g);
        const double W = pi*d*d*d/6*(rhoP - rhoF)*g;
        const double Re = rhoF*std::pow(t.u, 2 - n)*std::pow(d, n)/K;
        EXPECT_REL(t.Re, Re, 1e-10);
        EXPECT_REL(0.5*dallavalleCd(Re)*rhoF*pi*d*d/4*t.u*t.u, W, 1e-11);

        const terminalResult newt = terminalVelocity(*drag, d, rhoP, rhoF, K, g);
        std::printf("  %6g %6g %6g %12.5g %12.5g %10.4g %12.5g\n",
            rhoF, K, n, t.u, t.mu, t.Re, newt.u);
    }
}


TEST(settling, rheologyModelOverloadIsThePowerLaw)
{
    auto drag = buildDrag("dragModel DiFelice;");
    auto rheology = rheologyModel::New
    (
        slurryTest::dictionaryFromString
        (
            "rheologyModel powerLaw; powerLawCoeffs { K 0.05; n 0.6; }"
        )
    );
    const double d = 4e-4, rhoP = 2800, rhoF = 1200;
    const terminalResult a = terminalVelocity(*drag, d, rhoP, rhoF, *rheology, g);
    const terminalResult b =
        terminalVelocityPowerLaw(*drag, d, rhoP, rhoF, 0.05, 0.6, g);
    EXPECT_GT(a.gammaDot, 1.0);     // far above the floor gammaDotMin
    EXPECT_REL(a.u, b.u, 1e-12);

    // The paper's 30 % slurry law (K 1.49, n 0.132): unregularised, a
    // 400 um grain settles at ~6e-9 m/s (gammaDot ~1e-5 1/s, mu_app
    // ~2e4 Pa s); with the default floor gammaDotMin = 1e-3 1/s the
    // solution lies below the floor, so the grain settles as in a
    // Newtonian liquid of viscosity maxViscosity: the regularisation,
    // not the power law, sets the answer
    auto slurry = rheologyModel::New
    (
        slurryTest::dictionaryFromString
        (
            "rheologyModel powerLaw; powerLawCoeffs { K 1.49; n 0.132; }"
        )
    );
    const terminalResult raw =
        terminalVelocityPowerLaw(*drag, d, rhoP, 1300, 1.49, 0.132, g);
    const terminalResult reg = terminalVelocity(*drag, d, rhoP, 1300, *slurry, g);
    const terminalResult newt =
        terminalVelocity(*drag, d, rhoP, 1300, slurry->maxViscosity(), g);
    std::printf("  K 1.49, n 0.132: u = %.4g m/s unregularised, %.4g m/s"
        " with gammaDotMin 1e-3 (mu = %.4g Pa s)\n", raw.u, reg.u, reg.mu);
    EXPECT_LT(raw.gammaDot, 1e-3);
    EXPECT_REL(reg.u, newt.u, 1e-12);
    EXPECT_REL(reg.mu, slurry->maxViscosity(), 1e-14);
}


// * * * * * * * * * * * * * * Richardson-Zaki * * * * * * * * * * * * * * * //

TEST(settling, richardsonZakiExponentsAgainstTable)
{
    for (const auto& row : csvRows(slurryTest::chiRichardsonZakiCsv()))
    {
        const double Re = toDouble(row[0]);
        EXPECT_NEAR(richardsonZakiExponent(Re), toDouble(row[2]), 5e-5)
            << "Re = " << Re;
        EXPECT_NEAR(garsideAlDibouniExponent(Re), toDouble(row[3]), 5e-5)
            << "Re = " << Re;
    }
    // Limits of Garside & Al-Dibouni: 5.1 at Re -> 0, 2.7 at Re -> inf
    EXPECT_NEAR(garsideAlDibouniExponent(0), 5.1, 1e-15);
    EXPECT_NEAR(garsideAlDibouniExponent(1e12), 2.7, 1e-6);
    EXPECT_REL
    (
        richardsonZakiVelocity(0.1, 0.3, 4.65), 0.1*std::pow(0.7, 4.65), 1e-15
    );
}


// * * * * * * * * * * * * * * Hindered settling * * * * * * * * * * * * * * //

TEST(settling, hinderedDiFeliceAgainstRichardsonZaki)
{
    // Di Felice drag + mixture buoyancy (-V_p grad p, grad p = rho_mix g)
    // against u_t eps^n_RZ, phi = 0.1 ... 0.5.  Tolerances: 5 % where the
    // terminal Re_t is below 1 or above 100 (observed up to 4.3 %), 20 %
    // for 1 <= Re_t <= 100 (observed up to 19 % at phi = 0.5, where chi
    // has its dip and the hindered Re falls well below Re_t).  For scale:
    // the two accepted correlations of the same quantity, Richardson-Zaki
    // and Garside & Al-Dibouni, differ by up to 40 % at phi = 0.5.
    auto drag = buildDrag("dragModel DiFelice;");

    std::vector<sphereCase> cases = tableCases();
    cases.push_back({"glass 0.25mm rho2800 in water", 2.5e-4, 2800, 1000, 1e-3});
    cases.push_back({"glass 0.4mm in water", 4e-4, 2500, 1000, 1e-3});

    double worstOuter = 0, worstMiddle = 0;
    for (const sphereCase& c : cases)
    {
        const hinderedResult h0 = hinderedSettlingVelocity
        (
            *drag, c.d, c.rhoP, c.rhoF, c.mu, g, 0
        );
        EXPECT_REL(h0.u, h0.uT, 1e-12) << c.name;

        const double nRZ = richardsonZakiExponent(h0.ReT);
        const double nGA = garsideAlDibouniExponent(h0.ReT);
        const bool middle = h0.ReT >= 1 && h0.ReT <= 100;
        std::printf("  %s: Re_t = %.4g, n_RZ = %.4f, n_GA = %.4f\n",
            c.name.c_str(), h0.ReT, nRZ, nGA);
        std::printf("    %5s %9s %9s %9s %9s %9s\n",
            "phi", "u/u_t", "RZ", "dev RZ", "GA", "n_eff");

        for (const double phi : {0.1, 0.2, 0.3, 0.4, 0.5})
        {
            const hinderedResult h = hinderedSettlingVelocity
            (
                *drag, c.d, c.rhoP, c.rhoF, c.mu, g, phi
            );
            const double eps = 1 - phi;

            // The balance it solved: drag on the interstitial slip u/eps
            // = eps V (rhoP - rhoF) g
            const double W = eps*pi*c.d*c.d*c.d/6*(c.rhoP - c.rhoF)*g;
            EXPECT_REL(drag->beta(c.d, eps, c.rhoF, c.mu, h.ur)*h.ur, W, 1e-11);
            EXPECT_REL(h.ur, h.u/eps, 1e-15);

            const double rz = std::pow(eps, nRZ);
            const double dev = h.ratio/rz - 1;
            std::printf("    %5.1f %9.4f %9.4f %+8.1f%% %9.4f %9.3f\n",
                phi, h.ratio, rz, 100*dev, std::pow(eps, nGA),
                std::log(h.ratio)/std::log(eps));

            if (middle)
            {
                worstMiddle = std::max(worstMiddle, std::abs(dev));
                EXPECT_LT(std::abs(dev), 0.20) << c.name << " phi " << phi;
            }
            else
            {
                worstOuter = std::max(worstOuter, std::abs(dev));
                EXPECT_LT(std::abs(dev), 0.05) << c.name << " phi " << phi;
            }
        }
    }
    std::printf("  worst |deviation| from Richardson-Zaki: %.1f %% (Re_t < 1"
        " or > 100), %.1f %% (1 <= Re_t <= 100)\n",
        100*worstOuter, 100*worstMiddle);
}


TEST(settling, hinderedExponentLimits)
{
    // With Di Felice and mixture buoyancy u/u_t = eps^n_eff with
    // n_eff -> chi + 1 = 4.7 at Re -> 0 (Cd ~ 1/Re) and -> (chi + 1)/2
    // ~ 2.35 at high Re (Cd ~ const); Richardson-Zaki: 4.65 and 2.39
    auto drag = buildDrag("dragModel DiFelice;");
    const double phi = 0.3, eps = 0.7;

    const hinderedResult low = hinderedSettlingVelocity
    (
        *drag, 1e-6, 2500, 1000, 1e-3, g, phi
    );
    const double nLow = std::log(low.ratio)/std::log(eps);
    EXPECT_LT(low.ReT, 1e-5);
    EXPECT_NEAR(nLow, 4.7, 0.01);

    const hinderedResult high = hinderedSettlingVelocity
    (
        *drag, 0.2, 7800, 1000, 1e-3, g, phi
    );
    const double nHigh = std::log(high.ratio)/std::log(eps);
    std::printf("  n_eff = %.4f at Re_t = %.3g, %.4f at Re_t = %.3g\n",
        nLow, low.ReT, nHigh, high.ReT);
    EXPECT_GT(high.ReT, 1e5);
    EXPECT_NEAR(nHigh, 2.35, 0.05);
}


TEST(settling, hydrostaticBuoyancyConventionIsNotRichardsonZaki)
{
    // With Archimedes buoyancy only (no eps on the weight) Di Felice drag
    // overestimates the hindered velocity badly: the convention matters
    auto drag = buildDrag("dragModel DiFelice;");
    const double d = 1e-4, rhoP = 2500, rhoF = 1000, mu = 1e-3, phi = 0.3;
    const hinderedResult mix =
        hinderedSettlingVelocity(*drag, d, rhoP, rhoF, mu, g, phi);
    const hinderedResult hyd = hinderedSettlingVelocity
    (
        *drag, d, rhoP, rhoF, mu, g, phi, buoyancyConvention::hydrostatic
    );
    const double rz = std::pow(1 - phi, richardsonZakiExponent(mix.ReT));
    std::printf("  phi = 0.3, Re_t = %.3g: u/u_t mixture %.4f, hydrostatic"
        " %.4f, Richardson-Zaki %.4f\n", mix.ReT, mix.ratio, hyd.ratio, rz);
    EXPECT_LT(std::abs(mix.ratio/rz - 1), 0.05);
    EXPECT_GT(hyd.ratio/rz - 1, 0.25);
}


// ************************************************************************* //
