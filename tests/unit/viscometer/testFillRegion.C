/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the fill regions of fillParticles
  (fillRegion.H): the selection by 'type' and 'arrangement', the points
  and volumes of each leaf, and the stop on an unknown type
\*---------------------------------------------------------------------------*/

#include "viscometerTestTools.H"
#include "fillRegion.H"
#include "ringPacking.H"
#include "IStringStream.H"

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

dictionary regionDict(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}


//- The points and volumes of the region of the dictionary
struct filled
{
    word type;
    std::vector<vec3> points;
    std::vector<scalar> volumes;
};


filled fillFrom(const dictionary& dict, const fillDomain& domain)
{
    filled f;
    autoPtr<fillRegion> region = fillRegion::New(dict, domain);
    f.type = region->type();
    region->fill(f.points, f.volumes);
    return f;
}

} // End anonymous namespace


TEST(fillRegion, boxFillsACellCentredLattice)
{
    fillDomain domain;
    domain.dimension = 2;
    const filled f = fillFrom
    (
        regionDict
        (
            "type box; min (0 0 0); max (0.1 0.05 0); spacing 0.01;"
        ),
        domain
    );
    EXPECT_EQ(f.type, "box");
    ASSERT_EQ(f.points.size(), 50u);
    EXPECT_NEAR(f.points[0][0], 0.005, 1e-15);
    EXPECT_NEAR(f.points[0][1], 0.005, 1e-15);
    const double area = std::accumulate(f.volumes.begin(), f.volumes.end(), 0.0);
    EXPECT_NEAR(area, 0.1*0.05, 1e-15);
}


TEST(fillRegion, annulusFillsRingsOfEqualCounts)
{
    fillDomain domain;
    domain.dimension = 3;
    const filled f = fillFrom
    (
        regionDict
        (
            "type annulus; centre (0 0 0); innerRadius 0.01;"
            " outerRadius 0.012; spacing 0.001; rings 2; perRing 40;"
            " zMin 0; zMax 0.003; layers 3;"
        ),
        domain
    );
    EXPECT_EQ(f.type, "annulus");
    ASSERT_EQ(f.points.size(), 2u*40u*3u);
    for (const vec3& x : f.points)
    {
        const double r = std::hypot(x[0], x[1]);
        EXPECT_TRUE(std::abs(r - 0.0105) < 1e-12 || std::abs(r - 0.0115) < 1e-12);
    }
    const double volume =
        std::accumulate(f.volumes.begin(), f.volumes.end(), 0.0);
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(volume, pi*(0.012*0.012 - 0.01*0.01)*0.003, 1e-15);
}


TEST(fillRegion, randomAnnulusKeepsItsDistance)
{
    fillDomain domain;
    domain.dimension = 2;
    const filled f = fillFrom
    (
        regionDict
        (
            "type annulus; arrangement random; centre (0 0 0);"
            " innerRadius 0.01; outerRadius 0.012; count 60;"
            " minDistance 0.0005; seed 3;"
        ),
        domain
    );
    EXPECT_EQ(f.type, "randomAnnulus");
    ASSERT_EQ(f.points.size(), 60u);
    double closest = 1;
    for (std::size_t i = 0; i < f.points.size(); ++i)
    {
        for (std::size_t j = 0; j < i; ++j)
        {
            closest = std::min(closest, (f.points[i] - f.points[j]).norm());
        }
    }
    EXPECT_GE(closest, 0.0005);
}


TEST(fillRegion, unknownTypeStops)
{
    fillDomain domain;
    EXPECT_THROW
    (
        fillRegion::New(regionDict("type sphere; radius 1;"), domain),
        Foam::error
    );
}


// The gap's ring packing written as an annulus region and filled gives
// the packing's count
TEST(fillRegion, annulusPlacesTheGapPacking)
{
    const double Ri = 0.007, Ro = 0.0075929, d = 1e-4;
    const ringPacking p = packAnnulusRings(Ri, Ro, d, 0.2, 0);
    ASSERT_GT(p.count, 0);
    const double dr = p.rings > 1 ? p.ringSpacing() : p.lastRing - Ri;
    fillDomain domain;
    domain.dimension = 2;
    const filled f = fillFrom
    (
        regionDict
        (
            "type annulus; centre (0 0 0); innerRadius "
          + std::to_string(p.firstRing - 0.5*dr) + "; outerRadius "
          + std::to_string(p.lastRing + 0.5*dr) + "; spacing "
          + std::to_string(d) + "; rings " + std::to_string(p.rings)
          + "; perRing " + std::to_string(p.perRing) + ";"
        ),
        domain
    );
    EXPECT_EQ(long(f.points.size()), p.count);
}


// ************************************************************************* //
