/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Helpers shared by the unit tests.

      - errorMessage(f): run f, which must stop with an OpenFOAM fatal error,
        and return the error's message (empty string and a test failure if
        it did not stop)
      - dictionaryFromString(text): parse a dictionary from text
      - scratchDir(name): a fresh folder under $TMPDIR for files of a test
      - EXPECT_REL(a, b, tol): |a - b| <= tol |b|, with both values printed

\*---------------------------------------------------------------------------*/

#ifndef slurryTestTools_H
#define slurryTestTools_H

#include <gtest/gtest.h>
#include "error.H"
#include "dictionary.H"
#include "IStringStream.H"
#include "OSspecific.H"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

namespace slurryTest
{
inline ::testing::AssertionResult relativelyClose
(
    const char* aExpr,
    const char* bExpr,
    const char*,
    double a,
    double b,
    double tol
)
{
    if (std::abs(a - b) <= tol*std::abs(b))
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
        << aExpr << " = " << a << " and " << bExpr << " = " << b
        << " differ by " << std::abs(a - b)/std::abs(b)
        << " relative, more than " << tol;
}



inline std::string errorMessage(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const Foam::error& e)
    {
        return std::string(e.message()) + " | " + e.what();
    }
    ADD_FAILURE() << "expected a fatal error, none was raised";
    return std::string();
}


inline Foam::dictionary dictionaryFromString(const std::string& text)
{
    Foam::IStringStream is(text);
    return Foam::dictionary(is);
}


inline Foam::fileName scratchDir(const std::string& name)
{
    const char* tmp = std::getenv("TMPDIR");
    Foam::fileName dir =
        Foam::fileName(tmp ? tmp : "/tmp")/("slurryTest-" + name);
    Foam::rmDir(dir, true);
    Foam::mkDir(dir);
    return dir;
}

} // End namespace slurryTest

#define EXPECT_REL(a, b, tol) \
    EXPECT_PRED_FORMAT3(slurryTest::relativelyClose, a, b, tol)


#endif

// ************************************************************************* //
