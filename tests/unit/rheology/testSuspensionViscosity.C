/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the relative viscosity laws and of the
  suspension's viscosity with a generalised-Newtonian carrier
  (relativeViscosityModel, suspensionViscosity)
\*---------------------------------------------------------------------------*/

#include "rheologyTestTools.H"
#include "relativeViscosityModel.H"
#include "suspensionViscosity.H"

#include <cmath>
#include <string>

using namespace Foam::slurry;
using slurryTest::buildRheology;
using slurryTest::dictionaryFromString;
using slurryTest::errorMessage;

namespace
{

Foam::autoPtr<relativeViscosityModel> law(const std::string& text)
{
    return relativeViscosityModel::New(dictionaryFromString(text));
}

//- Boyer, Guazzelli & Pouliquen (2011): mu(J)/J at the J of phi, split
//  into its contact and hydrodynamic parts
void boyer(const double phi, double& contact, double& hydro)
{
    const double mu1 = 0.32, mu2 = 0.7, J0 = 0.005, phiM = 0.585;
    const double J = std::pow(phiM/phi - 1, 2);
    contact = (mu1 + (mu2 - mu1)/(1 + J0/J))/J;
    hydro = (J + 2.5*phiM*std::sqrt(J))/J;
}

} // End anonymous namespace


TEST(relativeViscosity, einsteinIsTheDiluteSlope)
{
    const auto m = law("relativeViscosity Einstein;");
    EXPECT_DOUBLE_EQ((*m)(0), 1);
    EXPECT_NEAR((*m)(0.04), 1.1, 1e-14);
    EXPECT_TRUE(std::isinf(m->phiMax()));
}


TEST(relativeViscosity, kriegerDoughertyDivergesAtPhiMax)
{
    const auto m = law
    (
        "relativeViscosity KriegerDougherty;"
        "KriegerDoughertyCoeffs { phiMax 0.6; intrinsicViscosity 2.5; }"
    );
    EXPECT_DOUBLE_EQ(m->phiMax(), 0.6);
    // The dilute slope is Einstein's
    const double eps = 1e-6;
    EXPECT_NEAR(((*m)(eps) - 1)/eps, 2.5, 1e-5);
    // (1 - 0.3/0.6)^(-1.5) = 2^1.5
    EXPECT_NEAR((*m)(0.3), std::pow(2.0, 1.5), 1e-12);
}


TEST(relativeViscosity, boyerHydrodynamicIsTheHydrodynamicPartOfTheirLaw)
{
    const auto m = law("relativeViscosity BoyerHydrodynamic;");
    EXPECT_DOUBLE_EQ(m->phiMax(), 0.585);
    for (const double phi : {0.01, 0.133, 0.26, 0.4, 0.55})
    {
        double contact, hydro;
        boyer(phi, contact, hydro);
        EXPECT_NEAR((*m)(phi), hydro, 1e-12*hydro) << "phi " << phi;
        EXPECT_GT(contact, 0);
    }
    // Their total (contact + hydrodynamic): about 1.49 at 0.133 and 7.4
    // at 0.40
    double c, h;
    boyer(0.133, c, h);
    EXPECT_NEAR(c + h, 1.49, 0.01);
    boyer(0.40, c, h);
    EXPECT_NEAR(c + h, 7.4, 0.1);
}


TEST(relativeViscosity, unknownLawListsTheValidOnes)
{
    const std::string msg = errorMessage
    (
        []() { law("relativeViscosity Krieger;"); }
    );
    for (const char* valid : {"Einstein", "KriegerDougherty", "BoyerHydrodynamic"})
    {
        EXPECT_NE(msg.find(valid), std::string::npos) << msg;
    }
}


TEST(relativeViscosity, badCoefficientIsRefused)
{
    const std::string msg = errorMessage
    (
        []()
        {
            law
            (
                "relativeViscosity BoyerHydrodynamic;"
                "BoyerHydrodynamicCoeffs { phiMax 1.5; }"
            );
        }
    );
    EXPECT_NE(msg.find("phiMax"), std::string::npos) << msg;
}


TEST(suspensionViscosity, defaultIsBoyerHydrodynamicWithTheAmplifiedRate)
{
    const suspensionViscosity s(dictionaryFromString(""));
    ASSERT_TRUE(s.active());
    const double phi = 0.3;
    const double r = 1 + 2.5*phi/(1 - phi/0.585);
    EXPECT_NEAR(s.ratio(phi), r, 1e-12);
    EXPECT_NEAR(s.shearRateFactor(phi), std::sqrt(r/(1 - phi)), 1e-12);
    EXPECT_DOUBLE_EQ(s.ratio(0), 1);
    EXPECT_DOUBLE_EQ(s.shearRateFactor(0), 1);
}


TEST(suspensionViscosity, noneAddsNothing)
{
    const suspensionViscosity s
    (
        dictionaryFromString("relativeViscosity none;")
    );
    EXPECT_FALSE(s.active());
    EXPECT_DOUBLE_EQ(s.ratio(0.4), 1);
}


TEST(suspensionViscosity, capHoldsPastTheDivergence)
{
    const suspensionViscosity s
    (
        dictionaryFromString("maxRelativeViscosity 20;")
    );
    EXPECT_NEAR(s.ratio(0.584), 20, 1e-9);
    EXPECT_NEAR(s.ratio(0.7), 20, 1e-9);
    EXPECT_LT(s.ratio(0.5), 20);
    EXPECT_TRUE(std::isfinite(s.shearRateFactor(0.7)));
}


// A power-law carrier mixed at the amplified shear rate is a power law
// of the same n whose consistency is Chateau, Ovarlez & Trung's (2008)
// K(phi)/K = (1 - phi)^((1 - n)/2) mu_r^((1 + n)/2)
TEST(suspensionViscosity, powerLawCarrierGivesChateauConsistency)
{
    const double K = 1.49, n = 0.3;
    const auto carrier = buildRheology
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1.49; n 0.3; "
        "gammaDotMin 1e-9; }"
    );
    const suspensionViscosity s(dictionaryFromString(""));
    for (const double phi : {0.05, 0.2, 0.4})
    {
        const double r = s.ratio(phi);
        const double X = s.shearRateFactor(phi);
        const double expected =
            std::pow(1 - phi, (1 - n)/2)*std::pow(r, (1 + n)/2);
        for (const double rate : {0.5, 10.0, 300.0})
        {
            const double eta = r*carrier->viscosity(X*rate);
            const double Kphi = eta/std::pow(rate, n - 1);
            EXPECT_NEAR(Kphi/K, expected, 1e-10*expected)
                << "phi " << phi << ", rate " << rate;
        }
    }
}


TEST(suspensionViscosity, bulkRateScalesTheConsistencyByMuR)
{
    const suspensionViscosity s
    (
        dictionaryFromString("carrierShearRate bulk;")
    );
    EXPECT_DOUBLE_EQ(s.shearRateFactor(0.3), 1);
}


TEST(suspensionViscosity, unknownEntryIsRefused)
{
    const std::string msg = errorMessage
    (
        []() { suspensionViscosity s(dictionaryFromString("phiMax 0.6;")); }
    );
    EXPECT_NE(msg.find("phiMax"), std::string::npos) << msg;
}


TEST(suspensionViscosity, factorsOfFluidFractions)
{
    const suspensionViscosity s(dictionaryFromString(""));
    const double phi[3] = {0, 0.1, 0.4};
    double r[3], X[3];
    s.factors(phi, 3, r, X);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_DOUBLE_EQ(r[a], s.ratio(phi[a]));
        EXPECT_DOUBLE_EQ(X[a], s.shearRateFactor(phi[a]));
    }
    EXPECT_TRUE(s.wallCorrection());
    EXPECT_EQ(s.wallCorrectionInterval(), 10);
}


// ************************************************************************* //
