/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Helpers of the DEM contact-physics tests: pair coefficients from
    material constants, a contact law from its parts, and reporting of a
    measured error (printed and recorded as a test property).

\*---------------------------------------------------------------------------*/

#ifndef demTestTools_H
#define demTestTools_H

#include <gtest/gtest.h>
#include "contactLaw.H"
#include "surfaceContact.H"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace demTest
{

using namespace Foam::slurry::granular;
using Foam::slurry::vec3;
using Foam::slurry::surfaceContact;

//- Coefficients of a pair from the two materials' Y and nu
inline pairCoeffs coeffs
(
    const double Y1, const double nu1,
    const double Y2, const double nu2,
    const double e, const double mu, const double muR = 0
)
{
    pairCoeffs c;
    c.Ystar = effectiveYoungsModulus(Y1, nu1, Y2, nu2);
    c.Gstar = effectiveShearModulus(Y1, nu1, Y2, nu2);
    c.restitution = e;
    c.beta = dampingBeta(e);
    c.friction = mu;
    c.rollingFriction = muR;
    return c;
}


inline contactLaw law
(
    const tangentialModel t,
    const dampingModel d,
    const rollingModel r = rollingModel::none,
    const bool allowAttraction = false
)
{
    contactLaw l;
    l.tangential = t;
    l.damping = d;
    l.rolling = r;
    l.allowAttraction = allowAttraction;
    return l;
}


inline double relErr(const double value, const double reference)
{
    return std::fabs(value - reference)/std::fabs(reference);
}


//- Print "name = value" and record it as a property of the running test
inline void report(const std::string& name, const double value)
{
    std::ostringstream os;
    os << std::setprecision(6) << value;
    std::cout << "    [dem] " << name << " = " << os.str() << std::endl;
    ::testing::Test::RecordProperty(name, os.str());
}

} // End namespace demTest

#endif

// ************************************************************************* //
