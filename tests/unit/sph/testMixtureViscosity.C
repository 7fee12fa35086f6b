/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the mixture's viscosity of a liquid carrying the
  solids' suspension stress (mixtureViscosity.H): r mu_carrier(X gammaDot),
  the carrier's own viscosity kept apart, and the suspension's share
\*---------------------------------------------------------------------------*/

#include "mixtureViscosity.H"
#include "slurryTestTools.H"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace Foam::slurry;

namespace
{

Foam::autoPtr<rheologyModel> carrier(const std::string& text)
{
    return rheologyModel::New(slurryTest::dictionaryFromString(text));
}

} // End anonymous namespace


TEST(mixtureViscosity, newtonianCarrierScalesByTheRelativeViscosity)
{
    const auto water = carrier("rheologyModel Newtonian; NewtonianCoeffs { mu 1e-3; }");
    const std::vector<double> r{1, 1.5, 4}, X{1, 1.3, 2.1};
    std::vector<double> carrierMu(3), share(3), mu(3), scratch;
    const mixtureFields f{r.data(), X.data(), carrierMu.data(), share.data()};
    mixtureViscosity(*water, nullptr, f, 3, mu.data(), scratch);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_DOUBLE_EQ(carrierMu[a], 1e-3);
        EXPECT_DOUBLE_EQ(mu[a], r[a]*1e-3);
        EXPECT_NEAR(share[a], 1 - 1/r[a], 1e-15);
    }
}


// A power law at the amplified rate: r K (X gammaDot)^(n - 1); the
// carrier's at the bulk rate
TEST(mixtureViscosity, powerLawCarrierAtTheAmplifiedRate)
{
    const double K = 1.49, n = 0.3;
    const auto pl = carrier
    (
        "rheologyModel powerLaw; powerLawCoeffs { K 1.49; n 0.3; gammaDotMin 1e-9; }"
    );
    const std::vector<double> r{1, 2, 3}, X{1, 1.6, 2.4}, rate{5, 50, 500};
    std::vector<double> carrierMu(3), share(3), mu(3), scratch;
    const mixtureFields f{r.data(), X.data(), carrierMu.data(), share.data()};
    mixtureViscosity(*pl, rate.data(), f, 3, mu.data(), scratch);
    for (int a = 0; a < 3; ++a)
    {
        const double muC = K*std::pow(rate[a], n - 1);
        const double muM = r[a]*K*std::pow(X[a]*rate[a], n - 1);
        EXPECT_NEAR(carrierMu[a], muC, 1e-12*muC);
        EXPECT_NEAR(mu[a], muM, 1e-12*muM);
        EXPECT_NEAR(share[a], 1 - muC/muM, 1e-12);
    }
    // Without solids (r = X = 1) the mixture is the carrier
    EXPECT_DOUBLE_EQ(mu[0], carrierMu[0]);
    EXPECT_DOUBLE_EQ(share[0], 0);
}


// ************************************************************************* //
