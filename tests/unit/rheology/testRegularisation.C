/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the rheology regularisation (shear-rate floor,
  viscosity clamp, default floor, maxViscosity as a bound)
\*---------------------------------------------------------------------------*/

#include "rheologyTestTools.H"
#include "rheologyModel.H"
#include "OStringStream.H"

#include <cmath>
#include <string>
#include <vector>

using namespace Foam::slurry;
using slurryTest::buildRheology;
using slurryTest::shearRates;

namespace
{

// Shear rates over 24 decades, zero included
std::vector<double> sweep()
{
    std::vector<double> g{0};
    for (double x = 1e-12; x < 1e12; x *= 1.3)
    {
        g.push_back(x);
    }
    return g;
}

std::string info(const rheologyModel& model)
{
    Foam::OStringStream os;
    model.writeInfo(os);
    return os.str();
}

//- The line of writeInfo output that starts with key
std::string infoLine(const std::string& text, const std::string& key)
{
    const std::size_t p = text.find("    " + key + " ");
    if (p == std::string::npos)
    {
        return std::string();
    }
    return text.substr(p, text.find('\n', p) - p);
}

} // End anonymous namespace


TEST(rheologyRegularisation, powerLawDefaultFloorIsPrinted)
{
    // n < 1 and no limits given: gammaDotMin = 1e-3 1/s
    auto model = buildRheology
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1.49; n 0.132; }"
    );
    EXPECT_EQ(model->limits().gammaDotMin, rheologyModel::defaultGammaDotMin);
    EXPECT_EQ(rheologyModel::defaultGammaDotMin, 1e-3);

    const double muRest = 1.49*std::pow(1e-3, 0.132 - 1);
    EXPECT_REL(model->viscosity(0), muRest, 1e-14);
    EXPECT_REL(model->viscosity(1e-5), muRest, 1e-14);
    EXPECT_REL(model->maxViscosity(), muRest, 1e-14);
    EXPECT_TRUE(std::isfinite(model->maxViscosity()));

    const std::string text = info(*model);
    const std::string line = infoLine(text, "gammaDotMin");
    EXPECT_NE(line.find("0.001"), std::string::npos) << text;
    EXPECT_NE(line.find("(default)"), std::string::npos) << text;
    EXPECT_NE(infoLine(text, "muMax").find("none"), std::string::npos) << text;
    EXPECT_NE(infoLine(text, "maxViscosity").find("Pa s"), std::string::npos);
}


TEST(rheologyRegularisation, muMaxAloneReplacesTheDefaultFloor)
{
    auto model = buildRheology
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1.49; n 0.132; muMax 30; }"
    );
    EXPECT_EQ(model->limits().gammaDotMin, 0);
    EXPECT_EQ(model->viscosity(0), 30);
    EXPECT_EQ(model->maxViscosity(), 30);
    // Above the crossover the power law itself
    EXPECT_REL(model->viscosity(10), 1.49*std::pow(10.0, 0.132 - 1), 1e-12);
}


TEST(rheologyRegularisation, floorAndClampHold)
{
    // Crossovers: mu = 4 at gammaDot = 1/16, mu = 0.04 at gammaDot = 625
    const char* text =
        "rheologyModel powerLaw;"
        " powerLawCoeffs"
        " { K 1; n 0.5; gammaDotMin 0.01; muMin 0.04; muMax 4; }";
    auto model = buildRheology(text);

    EXPECT_EQ(model->viscosity(0), 4);
    EXPECT_EQ(model->viscosity(0.05), 4);
    EXPECT_REL(model->viscosity(1), 1.0, 1e-15);
    EXPECT_REL(model->viscosity(100), 0.1, 1e-14);
    EXPECT_EQ(model->viscosity(1e6), 0.04);
    EXPECT_EQ(model->maxViscosity(), 4);

    for (const double g : sweep())
    {
        const double mu = model->viscosity(g);
        EXPECT_GE(mu, 0.04) << g;
        EXPECT_LE(mu, 4) << g;
    }

    // Floor only: constant below gammaDotMin
    auto floorOnly = buildRheology
    (
        "rheologyModel powerLaw;"
        " powerLawCoeffs { K 1; n 0.5; gammaDotMin 0.25; }"
    );
    EXPECT_EQ(floorOnly->viscosity(0), 2);
    EXPECT_EQ(floorOnly->viscosity(0.1), 2);
    EXPECT_EQ(floorOnly->maxViscosity(), 2);
    EXPECT_REL(floorOnly->viscosity(1), 1.0, 1e-15);
}


TEST(rheologyRegularisation, shearThickeningNeedsMuMax)
{
    auto model = buildRheology
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 0.01; n 1.5; muMax 2; }"
    );
    EXPECT_EQ(model->limits().gammaDotMin, 0);
    EXPECT_EQ(model->viscosity(0), 0);
    EXPECT_REL(model->viscosity(100), 0.1, 1e-14);
    EXPECT_EQ(model->viscosity(1e9), 2);
    EXPECT_EQ(model->maxViscosity(), 2);
}


TEST(rheologyRegularisation, maxViscosityBoundsEveryModel)
{
    const char* const models[] =
    {
        "rheologyModel Newtonian; NewtonianCoeffs { mu 1e-3; }",
        "rheologyModel powerLaw; powerLawCoeffs { K 10.87; n 0.244; }",
        "rheologyModel powerLaw; powerLawCoeffs { K 0.1; n 1.8; muMax 9; }",
        "rheologyModel BinghamPapanastasiou;"
        " BinghamPapanastasiouCoeffs { muP 0.01; tauY 2; m 100; }",
        "rheologyModel BinghamPapanastasiou;"
        " BinghamPapanastasiouCoeffs { muP 0.01; tauY 2; m 100; muMax 5; }",
        "rheologyModel HerschelBulkley;"
        " HerschelBulkleyCoeffs { tauY 2; K 0.5; n 0.6; m 100; }",
        "rheologyModel HerschelBulkley;"
        " HerschelBulkleyCoeffs { tauY 2; K 0.5; n 1.4; m 100; muMax 70; }",
        "rheologyModel Cross;"
        " CrossCoeffs { mu0 1; muInf 1e-3; lambda 0.5; m 0.7; gammaDotMin 2; }",
        "rheologyModel CarreauYasuda;"
        " CarreauYasudaCoeffs { mu0 1; muInf 1e-3; lambda 0.5; n 0.4; }",
        "rheologyModel CarreauYasuda;"
        " CarreauYasudaCoeffs { mu0 1; muInf 0.1; lambda 0.5; n 2; muMax 3; }",
        "rheologyModel Casson; CassonCoeffs { tauY 2; muC 0.005; m 100; }",
        "rheologyModel concentrationTable;"
        " concentrationTableCoeffs { concentration 0.7;"
        " table ((0.3 1.49 0.132) (0.8 11.87 0.298)); muMin 0.01; }"
    };

    const std::vector<double> g = sweep();
    for (const char* text : models)
    {
        auto model = buildRheology(text);
        const double muMax = model->maxViscosity();
        ASSERT_TRUE(std::isfinite(muMax)) << text;

        std::vector<double> mu(g.size());
        model->correct(g.data(), mu.data(), g.size());

        double largest = 0;
        for (std::size_t i = 0; i < g.size(); ++i)
        {
            EXPECT_TRUE(std::isfinite(mu[i])) << text << " at " << g[i];
            EXPECT_GE(mu[i], 0) << text << " at " << g[i];
            EXPECT_LE(mu[i], muMax) << text << " at " << g[i];
            largest = std::max(largest, mu[i]);
        }
        // ... and is reached (a tight bound, not just any large number)
        EXPECT_REL(largest, muMax, 1e-12) << text;
    }
}


TEST(rheologyRegularisation, yieldModelsAreFiniteAtRestWithoutLimits)
{
    for
    (
        const char* text :
        {
            "rheologyModel BinghamPapanastasiou;"
            " BinghamPapanastasiouCoeffs { muP 0.01; tauY 2; m 100; }",
            "rheologyModel Casson; CassonCoeffs { tauY 2; muC 0.005; m 100; }",
            "rheologyModel HerschelBulkley;"
            " HerschelBulkleyCoeffs { tauY 2; K 0.5; n 1; m 100; }"
        }
    )
    {
        auto model = buildRheology(text);
        EXPECT_EQ(model->limits().gammaDotMin, 0) << text;
        EXPECT_TRUE(std::isinf(model->limits().muMax)) << text;
        for (const double g : {0.0, 1e-300, 1e-20, 1e-10})
        {
            const double mu = model->viscosity(g);
            EXPECT_TRUE(std::isfinite(mu)) << text << " at " << g;
            EXPECT_REL(mu, model->maxViscosity(), 1e-8) << text << " at " << g;
        }
    }
}
