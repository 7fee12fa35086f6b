/*---------------------------------------------------------------------------*\
  slurryFoam: helpers of the viscometer unit tests
-------------------------------------------------------------------------------
Description
      - EXPECT_HAS(message, part): part is in message
      - dinGeometry(): the DIN 53019 / ISO 3219 size of the worked example
        of the validation notes (Ri = 13.33 mm, delta = 1.0847, L = 40 mm)
      - defaultSpeeds(): the 8 speeds of the paper's procedure, geometric
        from 3.5 to 350 rpm
      - exactTorques(g, K, n, rpm): the exact power-law bob torques

\*---------------------------------------------------------------------------*/

#ifndef viscometerTestTools_H
#define viscometerTestTools_H

#include "slurryTestTools.H"
#include "couetteRelations.H"

#include <cmath>
#include <string>
#include <vector>

namespace slurryTest
{



inline bool contains(const std::string& message, const std::string& part)
{
    return message.find(part) != std::string::npos;
}


//- Ri = 13.33 mm, Ro = 1.0847 Ri, L = 40 mm: validation notes section 1.1
//  (DIN 53019-1 / ISO 3219 size, e.g. an Anton Paar CC27 bob)
inline Foam::slurry::viscometer::couetteGeometry dinGeometry()
{
    return {13.33e-3, 1.0847*13.33e-3, 40e-3};
}


//- 3.5 to 350 rpm, 8 speeds in geometric progression (the paper's
//  procedure: 8 speeds between 3.5 and 350 rpm)
inline std::vector<double> defaultSpeeds()
{
    std::vector<double> rpm;
    for (int k = 0; k < 8; ++k)
    {
        rpm.push_back(3.5*std::pow(100.0, k/7.0));
    }
    return rpm;
}


inline std::vector<double> exactTorques
(
    const Foam::slurry::viscometer::couetteGeometry& g,
    const double K,
    const double n,
    const std::vector<double>& rpm
)
{
    using namespace Foam::slurry::viscometer;
    std::vector<double> M;
    for (const double r : rpm)
    {
        M.push_back(powerLawTorque(g, K, n, omegaFromRpm(r)));
    }
    return M;
}

} // End namespace slurryTest


#define EXPECT_HAS(message, part) \
    EXPECT_TRUE(slurryTest::contains(message, part)) \
        << "'" << (part) << "' not in the message:\n" << (message)

#endif

// ************************************************************************* //
