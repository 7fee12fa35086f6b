/*---------------------------------------------------------------------------*\
  slurryFoam: helpers of the coupling unit tests
-------------------------------------------------------------------------------
Description
      - buildDrag(text): dragModel::New on a dictionary parsed from text
        (the contents of a constant/couplingProperties)
      - EXPECT_HAS(message, part): part is a substring of message
      - failure(f): the message of the fatal error f raises

\*---------------------------------------------------------------------------*/

#ifndef couplingTestTools_H
#define couplingTestTools_H

#include "slurryTestTools.H"
#include "dragModel.H"

#include <cmath>
#include <functional>
#include <string>

namespace slurryTest
{

inline Foam::autoPtr<Foam::slurry::dragModel> buildDrag
(
    const std::string& text
)
{
    return Foam::slurry::dragModel::New(dictionaryFromString(text));
}




inline bool has(const std::string& message, const std::string& part)
{
    return message.find(part) != std::string::npos;
}

} // End namespace slurryTest


#define EXPECT_HAS(message, part) \
    EXPECT_TRUE(slurryTest::has(message, part)) \
        << "'" << (part) << "' not in the message:\n" << (message)

#endif

// ************************************************************************* //
