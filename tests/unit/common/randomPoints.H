/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Test helper: n points uniformly random in a domain box (zero along the
    axes beyond its dimension), reproducible by seed.  Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurryTest_randomPoints_H
#define slurryTest_randomPoints_H

#include "domainBox.H"

#include <random>
#include <vector>

namespace slurryTest
{

inline std::vector<Foam::slurry::vec3> randomPoints
(
    const Foam::slurry::domainBox& box,
    std::size_t n,
    int seed
)
{
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Foam::slurry::vec3> x(n);
    for (auto& p : x)
    {
        for (int a = 0; a < 3; ++a)
        {
            p[a] = a < box.dimension()
                 ? box.min()[a] + u(gen)*box.length()[a]
                 : 0.0;
        }
    }
    return x;
}

} // End namespace slurryTest

#endif

// ************************************************************************* //
