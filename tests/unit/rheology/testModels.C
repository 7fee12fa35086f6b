/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the rheology models against their closed
  formulas, selected through rheologyModel::New
\*---------------------------------------------------------------------------*/

#include "rheologyTestTools.H"
#include "rheologyModel.H"
#include "OStringStream.H"

#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

using namespace Foam::slurry;
using slurryTest::buildRheology;
using slurryTest::shearRates;

namespace
{

// Closed formulas, written out independently of the library.  The
// Papanastasiou term (1 - exp(-x))/gammaDot is evaluated from its series
// for x = m gammaDot < 1e-3, where 1 - exp(-x) would cancel.
double yieldTerm(double tauY, double m, double g)
{
    const double x = m*g;
    if (x < 1e-3)
    {
        return tauY*m*(1 - x/2 + x*x/6 - x*x*x/24 + x*x*x*x/120);
    }
    return tauY*(1 - std::exp(-x))/g;
}

// Every model with its limits switched off where the formula is bounded,
// so that viscosity() must equal the formula
const char* const unlimited[] =
{
    "rheologyModel Newtonian; NewtonianCoeffs { mu 1.3e-3; }",
    "rheologyModel powerLaw;"
    " powerLawCoeffs { K 2.5; n 0.4; gammaDotMin 0; muMax 1e300; }",
    "rheologyModel BinghamPapanastasiou;"
    " BinghamPapanastasiouCoeffs { muP 0.02; tauY 3; m 40; }",
    "rheologyModel HerschelBulkley;"
    " HerschelBulkleyCoeffs"
    " { tauY 3; K 0.7; n 0.55; m 40; gammaDotMin 0; muMax 1e300; }",
    "rheologyModel Cross;"
    " CrossCoeffs { mu0 2; muInf 0.004; lambda 0.3; m 0.8; }",
    "rheologyModel CarreauYasuda;"
    " CarreauYasudaCoeffs { mu0 2; muInf 0.004; lambda 0.3; n 0.35; a 1.7; }",
    "rheologyModel Casson;"
    " CassonCoeffs { tauY 3; muC 0.006; m 40; }",
    "rheologyModel concentrationTable;"
    " concentrationTableCoeffs { concentration 0.4;"
    " table ((0.3 1.49 0.132) (0.5 6.22 0.142) (0.65 10.87 0.244));"
    " gammaDotMin 0; muMax 1e300; }"
};

} // End anonymous namespace


TEST(rheologyModels, Newtonian)
{
    auto model = buildRheology(unlimited[0]);
    EXPECT_EQ(model->type(), "Newtonian");
    for (const double g : shearRates())
    {
        EXPECT_EQ(model->viscosity(g), 1.3e-3);
    }
    EXPECT_EQ(model->maxViscosity(), 1.3e-3);
}


TEST(rheologyModels, powerLaw)
{
    auto model = buildRheology(unlimited[1]);
    EXPECT_EQ(model->type(), "powerLaw");
    for (const double g : shearRates())
    {
        if (g > 0)
        {
            EXPECT_REL(model->viscosity(g), 2.5*std::pow(g, 0.4 - 1), 1e-12);
        }
    }
    // Infinite at rest: the cap
    EXPECT_EQ(model->viscosity(0), 1e300);

    // n = 1 is a constant K, also at rest
    auto newtonianLike = buildRheology
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 0.8; n 1; }"
    );
    EXPECT_EQ(newtonianLike->viscosity(0), 0.8);
    EXPECT_EQ(newtonianLike->viscosity(1e9), 0.8);
    EXPECT_EQ(newtonianLike->maxViscosity(), 0.8);
}


TEST(rheologyModels, BinghamPapanastasiou)
{
    auto model = buildRheology(unlimited[2]);
    EXPECT_EQ(model->type(), "BinghamPapanastasiou");
    for (const double g : shearRates())
    {
        EXPECT_REL(model->viscosity(g), 0.02 + yieldTerm(3, 40, g), 1e-12);
    }
    // Exact finite limit at rest, no NaN
    EXPECT_EQ(model->viscosity(0), 0.02 + 3*40);
    EXPECT_EQ(model->maxViscosity(), 0.02 + 3*40);
}


TEST(rheologyModels, HerschelBulkley)
{
    auto model = buildRheology(unlimited[3]);
    EXPECT_EQ(model->type(), "HerschelBulkley");
    for (const double g : shearRates())
    {
        if (g > 0)
        {
            EXPECT_REL
            (
                model->viscosity(g),
                yieldTerm(3, 40, g) + 0.7*std::pow(g, 0.55 - 1),
                1e-12
            );
        }
    }
    EXPECT_EQ(model->viscosity(0), 1e300);

    // n = 1: Bingham with plastic viscosity K, finite at rest without limits
    auto bingham = buildRheology
    (
        "rheologyModel HerschelBulkley;"
        " HerschelBulkleyCoeffs { tauY 3; K 0.02; n 1; m 40; }"
    );
    EXPECT_REL(bingham->viscosity(0), 3*40 + 0.02, 1e-15);
    EXPECT_REL(bingham->viscosity(2.0), yieldTerm(3, 40, 2.0) + 0.02, 1e-12);
    EXPECT_EQ(bingham->limits().gammaDotMin, 0);
}


TEST(rheologyModels, Cross)
{
    auto model = buildRheology(unlimited[4]);
    EXPECT_EQ(model->type(), "Cross");
    for (const double g : shearRates())
    {
        EXPECT_REL
        (
            model->viscosity(g),
            0.004 + (2 - 0.004)/(1 + std::pow(0.3*g, 0.8)),
            1e-12
        );
    }
    EXPECT_EQ(model->viscosity(0), 2);
    EXPECT_EQ(model->maxViscosity(), 2);
}


TEST(rheologyModels, CarreauYasuda)
{
    auto model = buildRheology(unlimited[5]);
    EXPECT_EQ(model->type(), "CarreauYasuda");
    for (const double g : shearRates())
    {
        EXPECT_REL
        (
            model->viscosity(g),
            0.004
          + (2 - 0.004)*std::pow(1 + std::pow(0.3*g, 1.7), (0.35 - 1)/1.7),
            1e-12
        );
    }
    EXPECT_EQ(model->viscosity(0), 2);

    // a defaults to 2: Carreau
    auto carreau = buildRheology
    (
        "rheologyModel CarreauYasuda;"
        " CarreauYasudaCoeffs { mu0 2; muInf 0; lambda 0.3; n 0.35; }"
    );
    EXPECT_REL
    (
        carreau->viscosity(5),
        2*std::pow(1 + 0.3*5*0.3*5, (0.35 - 1)/2),
        1e-12
    );
}


TEST(rheologyModels, Casson)
{
    auto model = buildRheology(unlimited[6]);
    EXPECT_EQ(model->type(), "Casson");
    for (const double g : shearRates())
    {
        const double s = std::sqrt(yieldTerm(3, 40, g)) + std::sqrt(0.006);
        EXPECT_REL(model->viscosity(g), s*s, 1e-12);
    }
    const double s0 = std::sqrt(3.0*40) + std::sqrt(0.006);
    EXPECT_REL(model->viscosity(0), s0*s0, 1e-15);
    EXPECT_REL(model->maxViscosity(), s0*s0, 1e-15);

    // At high shear the Casson stress sqrt(tau) = sqrt(tauY) + sqrt(muC g)
    const double g = 1e4;
    const double tau = model->viscosity(g)*g;
    EXPECT_REL(std::sqrt(tau), std::sqrt(3.0) + std::sqrt(0.006*g), 1e-12);
}


TEST(rheologyModels, concentrationTable)
{
    auto model = buildRheology(unlimited[7]);
    EXPECT_EQ(model->type(), "concentrationTable");

    // c = 0.4: halfway between the first two rows, K and n linear
    const double K = 0.5*(1.49 + 6.22);
    const double n = 0.5*(0.132 + 0.142);
    for (const double g : shearRates())
    {
        if (g > 0)
        {
            EXPECT_REL(model->viscosity(g), K*std::pow(g, n - 1), 1e-12);
        }
    }

    // logK: geometric mean of K
    auto logK = buildRheology
    (
        "rheologyModel concentrationTable;"
        " concentrationTableCoeffs { concentration 0.4; interpolation logK;"
        " table ((0.3 1.49 0.132) (0.5 6.22 0.142)); }"
    );
    EXPECT_REL
    (
        logK->viscosity(7),
        std::sqrt(1.49*6.22)*std::pow(7.0, n - 1),
        1e-12
    );

    // At a table point and at the table's ends: that row's power law
    for (const double c : {0.3, 0.5, 0.65})
    {
        const std::string text =
            "rheologyModel concentrationTable; concentrationTableCoeffs"
            " { concentration " + std::to_string(c) + ";"
            " table ((0.3 1.49 0.132) (0.5 6.22 0.142) (0.65 10.87 0.244)); }";
        auto m = buildRheology(text);
        const double Ki = c < 0.4 ? 1.49 : (c < 0.6 ? 6.22 : 10.87);
        const double ni = c < 0.4 ? 0.132 : (c < 0.6 ? 0.142 : 0.244);
        EXPECT_REL(m->viscosity(20), Ki*std::pow(20.0, ni - 1), 1e-12)
            << "at c = " << c;
    }
}


TEST(rheologyModels, onlyNewtonianIsNewtonian)
{
    for (const char* text : unlimited)
    {
        auto model = buildRheology(text);
        EXPECT_EQ(model->isNewtonian(), model->type() == "Newtonian")
            << model->type();
    }

    // A power law with n = 1 has the right values but is not Newtonian:
    // its limits may still apply
    auto p = buildRheology
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1e-3; n 1; }"
    );
    EXPECT_FALSE(p->isNewtonian());
}


TEST(rheologyModels, batchEqualsPointwise)
{
    // 1e5 shear rates from 1e-7 to 1e7 1/s, zeros included
    const std::size_t n = 100000;
    std::vector<double> g(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        g[i] = i % 97 == 0 ? 0 : std::pow(10.0, -7 + 14.0*i/(n - 1));
    }

    for (const char* text : unlimited)
    {
        auto model = buildRheology(text);
        std::vector<double> mu(n, -1), muSerial(n, -1);

        model->correct(g.data(), mu.data(), n);

        const int nThreads = omp_get_max_threads();
        omp_set_num_threads(1);
        model->correct(g.data(), muSerial.data(), n);
        omp_set_num_threads(nThreads);

        std::size_t nBad = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double ref = model->viscosity(g[i]);
            if
            (
                !(std::abs(mu[i] - ref) <= 1e-14*std::abs(ref))
             || mu[i] != muSerial[i]
            )
            {
                ++nBad;
            }
        }
        EXPECT_EQ(nBad, 0u) << model->type();

        // A sub-range writes only its own entries
        std::vector<double> part(n, -1);
        model->correct(g.data() + 10, part.data() + 10, 5);
        EXPECT_EQ(part[9], -1);
        EXPECT_EQ(part[15], -1);
        EXPECT_EQ(part[12], mu[12]) << model->type();
    }
}


TEST(rheologyModels, newtonianBatchNeedsNoShearRate)
{
    auto model = buildRheology(unlimited[0]);
    std::vector<double> mu(10000, 0);
    model->correct(nullptr, mu.data(), mu.size());
    for (const double m : mu)
    {
        ASSERT_EQ(m, 1.3e-3);
    }
}


TEST(rheologyModels, writeInfoPrintsEveryCoefficient)
{
    auto model = buildRheology(unlimited[5]);
    Foam::OStringStream os;
    model->writeInfo(os);
    const std::string info = os.str();
    for (const char* key : {"CarreauYasuda", "mu0", "muInf", "lambda", "n ",
        "a ", "1.7", "gammaDotMin", "muMin", "muMax", "maxViscosity"})
    {
        EXPECT_NE(info.find(key), std::string::npos)
            << "'" << key << "' missing in:\n" << info;
    }

    // Defaults are marked
    auto carreau = buildRheology
    (
        "rheologyModel CarreauYasuda;"
        " CarreauYasudaCoeffs { mu0 2; muInf 0; lambda 0.3; n 0.35; }"
    );
    Foam::OStringStream os2;
    carreau->writeInfo(os2);
    const std::string info2 = os2.str();
    const std::size_t a = info2.find("    a ");
    ASSERT_NE(a, std::string::npos) << info2;
    const std::string aLine = info2.substr(a, info2.find('\n', a) - a);
    EXPECT_NE(aLine.find("2"), std::string::npos) << aLine;
    EXPECT_NE(aLine.find("(default)"), std::string::npos) << aLine;
}
