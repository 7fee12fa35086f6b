/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boxRegion.H"
#include "inputChecks.H"
#include "sizeGuard.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace fillRegions
{
    defineTypeNameAndDebug(boxRegion, 0);
    addToRunTimeSelectionTable(fillRegion, boxRegion, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- 2D: rows along x, about dx sqrt(3)/2 apart (stretched to fill the
//  height exactly), alternate rows shifted by dx/2
void fillHexagonal
(
    const dictionary& region,
    const label dimension,
    const vector& lo,
    const vector& hi,
    const scalar dx,
    std::vector<slurry::vec3>& points,
    std::vector<scalar>& volumes
)
{
    if (dimension != 2)
    {
        FatalIOErrorInFunction(region)
            << "Entry 'packing hexagonal' in dictionary " << region.name()
            << ": hexagonal packing is 2D only" << nl
            << exit(FatalIOError);
    }
    const label nx = label(std::floor((hi.x() - lo.x())/dx + 1e-9));
    const label ny = max
    (
        label(1),
        label(std::round((hi.y() - lo.y())/(dx*std::sqrt(3.0)/2)))
    );
    const scalar dy = (hi.y() - lo.y())/ny;
    for (label j = 0; j < ny; ++j)
    {
        for (label i = 0; i < nx; ++i)
        {
            points.push_back
            (
                slurry::vec3
                (
                    lo.x() + (i + 0.25 + 0.5*(j % 2))*dx,
                    lo.y() + (j + 0.5)*dy,
                    lo.z()
                )
            );
            volumes.push_back(dx*dy);
        }
    }
}


//- A square (cubic) lattice, one layer along an axis of zero extent
void fillSquare
(
    const dictionary& region,
    const label dimension,
    const vector& lo,
    const vector& hi,
    const scalar dx,
    std::vector<slurry::vec3>& points,
    std::vector<scalar>& volumes
)
{
    label n[3];
    for (direction a = 0; a < 3; ++a)
    {
        const scalar L = hi[a] - lo[a];
        if (L < 0)
        {
            FatalIOErrorInFunction(region)
                << "Entries 'min' " << lo << " and 'max' " << hi
                << " in dictionary " << region.name()
                << ": max must not be below min" << nl << exit(FatalIOError);
        }
        n[a] = (L == 0) ? 1 : label(std::floor(L/dx + 1e-9));
        if (n[a] < 1)
        {
            FatalIOErrorInFunction(region)
                << "Region " << region.name() << " is thinner than one"
                << " spacing (" << dx << ") along axis " << label(a)
                << nl << exit(FatalIOError);
        }
    }

    for (label k = 0; k < n[2]; ++k)
    {
        for (label j = 0; j < n[1]; ++j)
        {
            for (label i = 0; i < n[0]; ++i)
            {
                const label ijk[3] = {i, j, k};
                slurry::vec3 p;
                for (direction a = 0; a < 3; ++a)
                {
                    p[a] =
                        (hi[a] == lo[a])
                      ? lo[a]
                      : lo[a] + (ijk[a] + 0.5)*dx;
                }
                points.push_back(p);
                volumes.push_back(std::pow(dx, dimension));
            }
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::fillRegions::boxRegion::fill
(
    std::vector<vec3>& points,
    std::vector<scalar>& volumes
) const
{
    const dictionary& region = dict_;
    input::checkEntries
    (
        region, {"type", "min", "max", "spacing", "packing"}
    );
    const vector lo = input::readVector(region, "min", "corner [m]");
    const vector hi = input::readVector(region, "max", "corner [m]");
    const scalar dx =
        input::readPositive(region, "spacing", "lattice spacing [m]");
    double count = 1;
    for (direction a = 0; a < 3; ++a)
    {
        const scalar L = hi[a] - lo[a];
        count *= (L > 0 ? L/dx : 1);
    }
    input::checkSize
    (
        region, "spacing", count, input::bytesPerParticle, "particles"
    );
    const bool hexagonal =
        region.found("packing")
     && input::readChoice
        (
            region, "packing", {"square", "hexagonal"}
        ) == "hexagonal";

    if (hexagonal)
    {
        fillHexagonal(region, domain_.dimension, lo, hi, dx, points, volumes);
    }
    else
    {
        fillSquare(region, domain_.dimension, lo, hi, dx, points, volumes);
    }
}


// ************************************************************************* //
