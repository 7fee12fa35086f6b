/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the drag laws: each formula against its
  published form written out literally here, limits (eps = 1, Re -> 0),
  the Di Felice exponent against the reference table, batch sweeps
  against one-particle calls, and the pressure-gradient force
\*---------------------------------------------------------------------------*/

#include "couplingTestTools.H"
#include "couplingReferenceData.H"
#include "dragModel.H"
#include "DiFeliceDragFormula.H"
#include "BeetstraDragFormula.H"
#include "ErgunWenYuDragFormula.H"
#include "pressureGradientForce.H"
#include "OStringStream.H"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace Foam::slurry;
using slurryTest::buildDrag;

namespace
{

constexpr double pi = 3.14159265358979323846;

// A 1 mm sphere in water: Re = eps rhoF d |u_r|/mu = 1000 eps |u_r| (SI)
constexpr double d = 1e-3;
constexpr double rhoF = 1000;
constexpr double mu = 1e-3;

//- The slip speed giving the (superficial) Reynolds number Re at eps
double slipFor(const double Re, const double eps)
{
    return Re*mu/(eps*rhoF*d);
}

const std::vector<double> reynoldsNumbers =
    {1e-6, 1e-3, 0.1, 0.5, 1, 3, 10, 31.6, 100, 500, 999, 1001, 1e4, 1e5};

const std::vector<double> fluidFractions = {0.35, 0.5, 0.7, 0.79, 0.8, 0.95, 1};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Dallavalle  * * * * * * * * * * * * * * * //

TEST(dragFormulas, dallavalleHandValues)
{
    // Cd = (0.63 + 4.8/sqrt(Re))^2, evaluated by hand
    EXPECT_REL(dallavalleCd(1), 29.4849, 1e-14);         // 5.43^2
    EXPECT_REL(dallavalleCd(100), 1.2321, 1e-14);        // 1.11^2
    EXPECT_REL(dallavalleCd(0.01), 2364.8769, 1e-14);    // 48.63^2
    EXPECT_REL(dallavalleCd(1e4), 0.459684, 1e-14);      // 0.678^2
}


TEST(dragFormulas, diFeliceChiAgainstTable)
{
    // reference/data/difelice_chi_richardson_zaki.csv, 4 decimals
    const auto rows = slurryTest::csvRows(slurryTest::chiRichardsonZakiCsv());
    ASSERT_EQ(rows.size(), 16u);
    for (const auto& row : rows)
    {
        const double Re = slurryTest::toDouble(row[0]);
        EXPECT_NEAR(diFeliceChi(Re), slurryTest::toDouble(row[1]), 5e-5)
            << "Re = " << Re;
    }

    // Minimum 3.05 at Re = 10^1.5, limit 3.7 at both ends (and at Re = 0)
    EXPECT_NEAR(diFeliceChi(std::pow(10.0, 1.5)), 3.05, 1e-15);
    EXPECT_EQ(diFeliceChi(0), 3.7);
    EXPECT_NEAR(diFeliceChi(1e-12), 3.7, 1e-12);
    EXPECT_NEAR(diFeliceChi(1e15), 3.7, 1e-12);
}


// * * * * * * * * * * * * * * * * Di Felice * * * * * * * * * * * * * * * * //

TEST(dragFormulas, diFeliceIsDallavalleAtEpsOne)
{
    auto drag = buildDrag("dragModel DiFelice;");
    for (const double Re : reynoldsNumbers)
    {
        const double u = slipFor(Re, 1);
        const double single =
            0.5*dallavalleCd(Re)*rhoF*pi*d*d/4*u;
        EXPECT_REL(drag->beta(d, 1, rhoF, mu, u), single, 1e-13)
            << "Re = " << Re;
    }
}


TEST(dragFormulas, diFeliceAgainstLiteralForm)
{
    // F = 1/2 Cd(Re) rhoF (pi d^2/4) eps^2 |u_r| u_r eps^-chi(Re),
    // Re = eps rhoF d |u_r|/mu, u_r interstitial (validation.md 5)
    auto drag = buildDrag("dragModel DiFelice;");
    const vec3 dir = vec3(0.3, -0.4, 1.2).normalized();

    for (const double eps : fluidFractions)
    {
        for (const double Re : reynoldsNumbers)
        {
            const double magUr = slipFor(Re, eps);
            const vec3 ur = magUr*dir;
            const double Rep = eps*rhoF*d*magUr/mu;
            const double chi =
                3.7 - 0.65*std::exp(-std::pow(1.5 - std::log10(Rep), 2)/2);
            const double Cd = std::pow(0.63 + 4.8/std::sqrt(Rep), 2);
            const vec3 literal =
                0.5*Cd*rhoF*(pi*d*d/4)*eps*eps*magUr*ur*std::pow(eps, -chi);

            const vec3 F = drag->force(d, eps, rhoF, mu, ur);
            EXPECT_REL(F.norm(), literal.norm(), 1e-12)
                << "eps = " << eps << ", Re = " << Re;
            EXPECT_NEAR((F - literal).norm(), 0, 1e-12*literal.norm());
        }
    }
}


TEST(dragFormulas, diFeliceStokesLimit)
{
    // At Re -> 0, Dallavalle Cd -> 23.04/Re: the drag is 0.96 of Stokes
    // drag, NOT Stokes (beta/(3 pi mu d) = (23.04 + 6.048 sqrt(Re) +
    // 0.3969 Re)/24); it crosses Stokes near Re = 0.03
    auto drag = buildDrag("dragModel DiFelice;");
    const double stokes = 3*pi*mu*d;

    EXPECT_REL(drag->beta(d, 1, rhoF, mu, 0)/stokes, 0.96, 1e-14);

    std::printf("  Di Felice (eps = 1) / Stokes drag at small Re:\n");
    for (const double Re : {1e-8, 1e-6, 1e-4, 1e-2, 0.0289, 0.1, 1.0})
    {
        const double ratio = drag->beta(d, 1, rhoF, mu, slipFor(Re, 1))/stokes;
        const double expected =
            (23.04 + 6.048*std::sqrt(Re) + 0.3969*Re)/24;
        std::printf("    Re = %-8g ratio = %.6f\n", Re, ratio);
        EXPECT_REL(ratio, expected, 1e-13) << "Re = " << Re;
    }
    EXPECT_NEAR(drag->beta(d, 1, rhoF, mu, slipFor(1e-8, 1))/stokes, 0.96, 1e-4);
}


// * * * * * * * * * * * * * * * * Beetstra  * * * * * * * * * * * * * * * * //

TEST(dragFormulas, beetstraAgainstLiteralForm)
{
    auto drag = buildDrag("dragModel Beetstra;");
    for (const double eps : fluidFractions)
    {
        const double phi = 1 - eps;
        for (const double Re : reynoldsNumbers)
        {
            // Beetstra et al. (2007) eq. as published, F = F^ 3 pi mu d U_s
            const double Fhat =
                10*phi/std::pow(1 - phi, 2)
              + std::pow(1 - phi, 2)*(1 + 1.5*std::sqrt(phi))
              + 0.413*Re/(24*std::pow(1 - phi, 2))
               *(1/(1 - phi) + 3*phi*(1 - phi) + 8.4*std::pow(Re, -0.343))
               /(1 + std::pow(10.0, 3*phi)*std::pow(Re, -(1 + 4*phi)/2));
            const double magUr = slipFor(Re, eps);
            const double literal = 3*pi*mu*d*(eps*magUr)*Fhat;

            EXPECT_REL
            (
                drag->beta(d, eps, rhoF, mu, magUr)*magUr, literal, 1e-12
            ) << "eps = " << eps << ", Re = " << Re;
        }
    }
}


TEST(dragFormulas, beetstraLimits)
{
    // Single sphere at Re = 0: Stokes drag exactly
    EXPECT_EQ(beetstraNormalisedDrag(0, 0), 1.0);
    auto drag = buildDrag("dragModel Beetstra;");
    EXPECT_REL(drag->beta(d, 1, rhoF, mu, 0), 3*pi*mu*d, 1e-15);

    // Re = 0, phi = 0.3: 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
    const double F0 = 10*0.3/0.49 + 0.49*(1 + 1.5*std::sqrt(0.3));
    EXPECT_REL(beetstraNormalisedDrag(0.3, 0), F0, 1e-14);
    EXPECT_REL(drag->beta(d, 0.7, rhoF, mu, 0), 3*pi*mu*d*0.7*F0, 1e-14);
}


// * * * * * * * * * * * * * * * Ergun / Wen-Yu  * * * * * * * * * * * * * * //

TEST(dragFormulas, ergunWenYuAgainstGidaspow)
{
    // Gidaspow (1994) exchange coefficient K [kg/m^3/s]; per particle
    // beta = K V/phi
    auto drag = buildDrag("dragModel ErgunWenYu;");
    const double V = pi*d*d*d/6;

    for (const double eps : fluidFractions)
    {
        const double phi = 1 - eps;
        for (const double Re : reynoldsNumbers)
        {
            const double magUr = slipFor(Re, eps);
            double beta = 0;
            if (eps < 0.8)
            {
                const double K =
                    150*phi*phi*mu/(eps*d*d) + 1.75*phi*rhoF*magUr/d;
                beta = K*V/phi;
            }
            else if (eps < 1)
            {
                const double Cd =
                    Re < 1000 ? 24/Re*(1 + 0.15*std::pow(Re, 0.687)) : 0.44;
                const double K =
                    0.75*Cd*eps*phi*rhoF*magUr/d*std::pow(eps, -2.65);
                beta = K*V/phi;
            }
            else
            {
                // phi = 0: the single-sphere limit of the same form
                const double Cd =
                    Re < 1000 ? 24/Re*(1 + 0.15*std::pow(Re, 0.687)) : 0.44;
                beta = 0.5*Cd*rhoF*pi*d*d/4*magUr;
            }
            EXPECT_REL(drag->beta(d, eps, rhoF, mu, magUr), beta, 1e-12)
                << "eps = " << eps << ", Re = " << Re;
        }
    }

    // Stokes at eps = 1, u_r = 0
    EXPECT_REL(drag->beta(d, 1, rhoF, mu, 0), 3*pi*mu*d, 1e-14);

    // The switch: with epsSwitch 0.5 the Wen-Yu branch is used at 0.6
    auto late = buildDrag
    (
        "dragModel ErgunWenYu; ErgunWenYuCoeffs { epsSwitch 0.5; }"
    );
    const ErgunWenYuFormula wenYu{0.0};
    const double u = slipFor(10, 0.6);
    EXPECT_REL
    (
        late->beta(d, 0.6, rhoF, mu, u), wenYu(d, 0.6, rhoF, mu, u), 1e-15
    );

    // Jump at the default switch, Re -> 0: Ergun 6.25 pi mu d vs Wen-Yu
    // 3 pi mu d 0.8^-2.65
    const double below = drag->beta(d, 0.8 - 1e-12, rhoF, mu, 0);
    const double above = drag->beta(d, 0.8, rhoF, mu, 0);
    EXPECT_REL(below, 6.25*pi*mu*d, 1e-9);
    EXPECT_REL(above, 3*pi*mu*d*std::pow(0.8, -2.65), 1e-14);
    std::printf
    (
        "  ErgunWenYu jump at eps = 0.8, Re -> 0: Ergun/WenYu = %.4f\n",
        below/above
    );
}


// * * * * * * * * * * * * * * * * * Stokes  * * * * * * * * * * * * * * * * //

TEST(dragFormulas, stokesIgnoresEps)
{
    auto drag = buildDrag("dragModel Stokes;");
    for (const double eps : fluidFractions)
    {
        EXPECT_REL(drag->beta(d, eps, rhoF, mu, 0.3), 3*pi*mu*d, 1e-15);
    }
}


// * * * * * * * * * * * * * * * All models  * * * * * * * * * * * * * * * * //

TEST(dragFormulas, everyModelFiniteAtRestAndIncreasing)
{
    const Foam::wordList models =
        dragModel::dictionaryConstructorTablePtr_->sortedToc();
    ASSERT_EQ(models.size(), 4);

    for (const Foam::word& m : models)
    {
        auto drag = buildDrag("dragModel " + m + ";");
        for (const double eps : fluidFractions)
        {
            const double b0 = drag->beta(d, eps, rhoF, mu, 0);
            EXPECT_TRUE(std::isfinite(b0) && b0 > 0) << m << " eps " << eps;

            // |F| = beta |u_r| increases with |u_r| (the settling solvers
            // rely on it; Wen-Yu's switch to Cd = 0.44 at Re = 1000 is a
            // small step up, 0.4384 -> 0.44)
            double Fprev = 0;
            for (double u = 1e-9; u < 1e3; u *= 1.5)
            {
                const double F = drag->beta(d, eps, rhoF, mu, u)*u;
                EXPECT_GT(F, Fprev) << m << " eps " << eps << " u " << u;
                Fprev = F;
            }
        }

        Foam::OStringStream os;
        drag->writeInfo(os);
        EXPECT_TRUE(slurryTest::has(os.str(), m)) << os.str();
    }
}


TEST(dragFormulas, sweepsMatchOneParticleCalls)
{
    // More particles than parallelThreshold: the OpenMP path
    const std::size_t n = 3*parallelThreshold + 7;
    std::vector<double> dd(n), eps(n), rho(n), visc(n), beta(n);
    std::vector<vec3> ur(n), F(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double t = double(i)/n;
        dd[i] = 1e-4*(1 + 9*t);
        eps[i] = 0.35 + 0.65*t;
        rho[i] = 1000 + 300*t;
        visc[i] = 1e-3*(1 + 50*t);
        ur[i] =
            vec3(std::sin(7.0*i), std::cos(3.0*i), t - 0.5)
           *std::pow(10.0, 4*t - 3);
    }
    ur[0] = vec3::Zero();

    dragSweepInputs in;
    in.n = n;
    in.d = dd.data();
    in.eps = eps.data();
    in.rhoF = rho.data();
    in.mu = visc.data();
    in.ur = ur.data();

    for
    (
        const Foam::word& m :
        dragModel::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        auto drag = buildDrag("dragModel " + m + ";");
        drag->checkSweepInputs(in);
        drag->betaSweep(in, beta.data());
        drag->forceSweep(in, F.data());
        for (std::size_t i = 0; i < n; i += 97)
        {
            const double b =
                drag->beta(dd[i], eps[i], rho[i], visc[i], ur[i].norm());
            EXPECT_DOUBLE_EQ(beta[i], b) << m << " particle " << i;
            const vec3 Fi = drag->force(dd[i], eps[i], rho[i], visc[i], ur[i]);
            EXPECT_NEAR((F[i] - Fi).norm(), 0, 1e-15*Fi.norm() + 1e-300)
                << m << " particle " << i;
        }
    }
}


// * * * * * * * * * * * * * * Pressure gradient  * * * * * * * * * * * * * //

TEST(dragFormulas, pressureGradientForceIsArchimedesAtRest)
{
    // Fluid at rest: grad(p) = rhoF g, so -V grad(p) = -rhoF V g (upward)
    const vec3 g(0, 0, -9.81);
    const double V = pi*d*d*d/6;
    const vec3 F = pressureGradientForce(V, rhoF*g);
    EXPECT_NEAR(F.z(), rhoF*V*9.81, 1e-18);
    EXPECT_EQ(F.x(), 0);

    const std::size_t n = 10;
    std::vector<double> Vp(n, V);
    std::vector<vec3> gradP(n, rhoF*g), Fp(n);
    pressureGradientForceSweep(n, Vp.data(), gradP.data(), Fp.data());
    for (const vec3& f : Fp)
    {
        EXPECT_EQ((f - F).norm(), 0);
    }
}


// ************************************************************************* //
