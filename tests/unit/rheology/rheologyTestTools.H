/*---------------------------------------------------------------------------*\
  slurryFoam: helpers of the rheology unit tests
-------------------------------------------------------------------------------
Description
      - buildRheology(text): rheologyModel::New on a dictionary parsed from
        text (the contents of a constant/rheologyProperties)
      - shearRates(): the shear rates [1/s] every model is checked at,
        0 and very large included

\*---------------------------------------------------------------------------*/

#ifndef rheologyTestTools_H
#define rheologyTestTools_H

#include "slurryTestTools.H"
#include "rheologyModel.H"

#include <cmath>
#include <string>
#include <vector>

namespace slurryTest
{

inline Foam::autoPtr<Foam::slurry::rheologyModel> buildRheology
(
    const std::string& text
)
{
    return Foam::slurry::rheologyModel::New(dictionaryFromString(text));
}




inline std::vector<double> shearRates()
{
    return {0, 1e-9, 1e-6, 1e-3, 0.01, 0.1, 1, 3.7, 10, 100, 1e3, 1e5, 1e9};
}

} // End namespace slurryTest


#endif

// ************************************************************************* //
