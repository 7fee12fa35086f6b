/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "annulusLattice.H"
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
    defineTypeNameAndDebug(annulusLattice, 0);
    addToRunTimeSelectionTable(fillRegion, annulusLattice, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The layers along z: their heights, the depth each stands for and
//  whether alternate layers are turned by half a step
struct zLayers
{
    std::vector<scalar> zs;
    scalar depth = 1;
    bool stagger = false;
};


zLayers readLayers
(
    const dictionary& region,
    const label dimension,
    const vector& c,
    const scalar dx
)
{
    zLayers layers;
    layers.zs = {c.z()};
    if (dimension != 3)
    {
        return layers;
    }
    layers.depth = dx;
    const scalar z0 = c.z() + region.get<scalar>("zMin");
    const scalar z1 = c.z() + region.get<scalar>("zMax");
    if (region.found("layers"))
    {
        layers.stagger = true;
        const label nz = slurry::input::readLabelAtLeast
        (
            region, "layers", 1, "number of layers along z"
        );
        if (!(z1 > z0))
        {
            FatalIOErrorInFunction(region)
                << "Entries 'zMin' and 'zMax' in dictionary "
                << region.name() << ": expected zMin < zMax" << nl
                << exit(FatalIOError);
        }
        layers.depth = (z1 - z0)/nz;
    }
    const label nz = label(std::floor((z1 - z0)/layers.depth + 1e-9));
    if (nz < 1)
    {
        FatalIOErrorInFunction(region)
            << "Entries 'zMin' and 'zMax' in dictionary " << region.name()
            << " span less than one spacing" << nl << exit(FatalIOError);
    }
    layers.zs.clear();
    for (label k = 0; k < nz; ++k)
    {
        layers.zs.push_back(z0 + (k + 0.5)*layers.depth);
    }
    return layers;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::fillRegions::annulusLattice::fill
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
         "spacing", "rings", "perRing", "angle", "zMin", "zMax", "layers"}
    );
    const vector c = input::readVector(region, "centre", "centre [m]");
    const scalar ri =
        input::readNonNegative(region, "innerRadius", "inner radius [m]");
    const scalar ro =
        input::readPositive(region, "outerRadius", "outer radius [m]");
    const scalar dx =
        input::readPositive(region, "spacing", "spacing [m]");
    const label perRing =
        region.found("perRing")
      ? input::readLabelAtLeast
        (
            region, "perRing", 1, "number of particles on every ring"
        )
      : 0;
    if (!(ro > ri + (perRing ? 0 : dx)))
    {
        FatalIOErrorInFunction(region)
            << "Entries 'innerRadius' " << ri << " and 'outerRadius' " << ro
            << " in dictionary " << region.name()
            << ": the gap must exceed "
            << (perRing ? word("zero") : "one spacing (" + name(dx) + ")")
            << nl << exit(FatalIOError);
    }

    // The particles the lattice will hold, before any is made
    {
        const scalar angle =
            input::readInRangeOrDefault
            (
                region, "angle", SMALL, 360, 360, "sector angle [deg]"
            )*constant::mathematical::pi/180;
        const double rings =
            region.found("rings")
          ? double(input::readLabelAtLeast(region, "rings", 1, "number of rings"))
          : std::max(1.0, (ro - ri)/(dx*std::sqrt(3.0)/2));
        const double perRingEstimate =
            perRing ? double(perRing) : std::max(1.0, angle*0.5*(ri + ro)/dx);
        double layersEstimate = 1;
        if (domain_.dimension == 3)
        {
            layersEstimate =
                region.found("layers")
              ? double(region.get<label>("layers"))
              : std::max
                (
                    1.0,
                    (region.get<scalar>("zMax") - region.get<scalar>("zMin"))
                   /dx
                );
        }
        input::checkSize
        (
            region, "spacing", rings*perRingEstimate*layersEstimate,
            input::bytesPerParticle, "particles"
        );
    }

    const zLayers layers = readLayers(region, domain_.dimension, c, dx);
    const std::vector<scalar>& zs = layers.zs;

    // Rings about dx sqrt(3)/2 apart (a whole number across the gap):
    // with alternate rings staggered by half a spacing the packing is
    // locally hexagonal, which the viscous sums see isotropically
    const label nr =
        region.found("rings")
      ? input::readLabelAtLeast(region, "rings", 1, "number of rings")
      : max
        (
            label(1),
            label(std::round((ro - ri)/(dx*std::sqrt(3.0)/2)))
        );
    // A sector 0 <= theta < angle (rotational periodicity) or the whole
    const scalar sector =
        input::readInRangeOrDefault
        (
            region, "angle", SMALL, 360, 360, "sector angle [deg]"
        )*constant::mathematical::pi/180;
    const scalar dr = (ro - ri)/nr;
    for (label k = 0; k < nr; ++k)
    {
        const scalar r = ri + (k + 0.5)*dr;
        const label nTheta =
            perRing ? perRing : max(label(1), label(std::round(sector*r/dx)));
        const scalar dTheta = sector/nTheta;
        for (std::size_t l = 0; l < zs.size(); ++l)
        {
            const scalar z = zs[l];
            const label turn = (k + (layers.stagger ? label(l) : 0)) % 2;
            for (label j = 0; j < nTheta; ++j)
            {
                const scalar theta = (j + 0.5*turn)*dTheta;
                points.push_back
                (
                    vec3
                    (
                        c.x() + r*std::cos(theta),
                        c.y() + r*std::sin(theta),
                        z
                    )
                );
                volumes.push_back(r*dTheta*dr*layers.depth);
            }
        }
    }
}


// ************************************************************************* //
