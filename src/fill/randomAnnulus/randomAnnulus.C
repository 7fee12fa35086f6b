/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "randomAnnulus.H"
#include "randomAnnulusPacking.H"
#include "inputChecks.H"
#include "sizeGuard.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace fillRegions
{
    defineTypeNameAndDebug(randomAnnulus, 0);
    addToRunTimeSelectionTable(fillRegion, randomAnnulus, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Stop unless a sector of the region is the domain's
void checkSector
(
    const dictionary& region,
    const scalar angleDeg,
    const scalar angle,
    const slurry::sectorPeriodicity* sector
)
{
    if
    (
        angleDeg < 360
     && (
            !sector || mag(angle - sector->angle()) > 1e-9*angle
         || sector->axis() != 2 || sector->origin().norm() > 0
        )
    )
    {
        FatalIOErrorInFunction(region)
            << "Entry 'angle' " << angleDeg << " in dictionary "
            << region.name() << ": a random packing of a sector needs the"
            << " domain's rotationalPeriodicity of the same angle about the"
            << " z axis through the origin (constant/sphDemProperties has "
            << (
                   sector
                 ? name(sector->angle()*180/constant::mathematical::pi)
                 + " deg about axis " + name(sector->axis())
                 : word("none")
               )
            << ")" << nl << exit(FatalIOError);
    }
}


//- The heights of the centres: the region's, the domain's when periodic
void readHeights
(
    const dictionary& region,
    const slurry::fillDomain& domain,
    const vector& c,
    const scalar minDistance,
    slurry::annulusRegion& g
)
{
    g.zMin = g.zMax = c.z();
    if (domain.dimension != 3)
    {
        return;
    }
    g.zMin = c.z() + region.get<scalar>("zMin");
    g.zMax = c.z() + region.get<scalar>("zMax");
    g.periodicZ = domain.periodicZ;
    if
    (
        g.periodicZ
     && (
            mag(g.zMin - domain.zMin) > 1e-9*minDistance
         || mag(g.zMax - domain.zMax) > 1e-9*minDistance
        )
    )
    {
        FatalIOErrorInFunction(region)
            << "Entries 'zMin' and 'zMax' in dictionary " << region.name()
            << ": the domain is periodic along z, so a random packing"
            << " must span its z range " << domain.zMin << " to "
            << domain.zMax << nl << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::fillRegions::randomAnnulus::fill
(
    std::vector<vec3>& points,
    std::vector<scalar>& volumes
) const
{
    const dictionary& region = dict_;
    input::checkEntries
    (
        region,
        {"type", "arrangement", "centre", "innerRadius", "outerRadius",
         "count", "minDistance", "seed", "angle", "zMin", "zMax"}
    );
    const vector c = input::readVector(region, "centre", "centre [m]");
    if (mag(vector(c.x(), c.y(), 0)) > 0)
    {
        FatalIOErrorInFunction(region)
            << "Entry 'centre' in dictionary " << region.name()
            << ": a random annulus is about the z axis, expected (0 0 z)"
            << nl << exit(FatalIOError);
    }
    annulusRegion g;
    g.rMin = input::readPositive
    (
        region, "innerRadius", "smallest radius of the centres [m]"
    );
    g.rMax = input::readPositive
    (
        region, "outerRadius", "largest radius of the centres [m]"
    );
    const label count = input::readLabelAtLeast
    (
        region, "count", 1, "number of particles"
    );
    const scalar minDistance = input::readPositive
    (
        region, "minDistance", "smallest centre distance [m]"
    );
    input::checkSize
    (
        region, "count", count, input::bytesPerParticle, "particles"
    );
    const label seed = region.getOrDefault<label>("seed", 1);
    const scalar angleDeg = input::readInRangeOrDefault
    (
        region, "angle", SMALL, 360, 360, "sector angle [deg]"
    );
    g.angle = angleDeg*constant::mathematical::pi/180;
    checkSector(region, angleDeg, g.angle, domain_.sector.get());
    readHeights(region, domain_, c, minDistance, g);
    const std::string wrong = g.check(minDistance);
    if (!wrong.empty())
    {
        FatalIOErrorInFunction(region)
            << "Dictionary " << region.name() << ": " << wrong.c_str() << nl
            << exit(FatalIOError);
    }

    const randomPacking p =
        packAnnulusRandomly(g, count, minDistance, std::uint64_t(seed));
    if (!p.converged)
    {
        FatalIOErrorInFunction(region)
            << "Dictionary " << region.name() << ": " << count
            << " centres do not fit " << minDistance << " apart (closest "
            << p.closest << " after " << p.sweeps << " sweeps"
            << (p.stalled ? ", jammed" : "") << "): the fraction is beyond"
            << " a random packing of that distance"
            << nl << exit(FatalIOError);
    }
    Info<< "    random annulus: " << count << " centres, closest "
        << p.closest << " (" << p.closest/minDistance << " minDistance) after "
        << p.sweeps << " sweeps" << nl;

    const scalar volume =
        0.5*g.angle*(sqr(g.rMax) - sqr(g.rMin))
       *(domain_.dimension == 3 ? g.zMax - g.zMin : 1)/count;
    for (const vec3& x : p.centres)
    {
        points.push_back(x);
        volumes.push_back(volume);
    }
}


// ************************************************************************* //
