/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ballistic.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "error.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace particleModels
{
    defineTypeNameAndDebug(ballistic, 0);
    addToRunTimeSelectionTable(particleModel, ballistic, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::ballistic::reflect()
{
    const domainBox& box = context_.domain;
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    const std::size_t n = set_.size();
    const double e = wallRestitution_;

    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int a = 0; a < box.dimension(); ++a)
        {
            if (box.periodic(a))
            {
                continue;
            }
            if (x[i][a] < box.min()[a])
            {
                x[i][a] = 2*box.min()[a] - x[i][a];
                v[i][a] = -e*v[i][a];
            }
            else if (x[i][a] > box.max()[a])
            {
                x[i][a] = 2*box.max()[a] - x[i][a];
                v[i][a] = -e*v[i][a];
            }
        }
        box.wrap(x[i]);
    }
}


void Foam::slurry::particleModels::ballistic::countNeighbours()
{
    const vec3* x = set_.position();
    std::int64_t* count = set_.get<std::int64_t>("neighbourCount").begin();
    const std::size_t n = set_.size();

    cells_->build(x, n);

    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        std::int64_t c = 0;
        cells_->forNeighbours
        (
            i, x,
            [&c](std::size_t, const vec3&, double) { ++c; }
        );
        count[i] = c;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleModels::ballistic::ballistic
(
    particleSet& set,
    const dictionary& dict,
    const solverContext& context
)
:
    particleModel(set, dict, context)
{
    const dictionary& c = input::subDict(dict, typeName + "Coeffs");
    input::checkEntries
    (
        c,
        {"wallRestitution", "neighbourRadius", "maxTravel"}
    );
    wallRestitution_ =
        input::readInRange(c, "wallRestitution", 0, 1, "restitution [-]");
    neighbourRadius_ =
        input::readPositive(c, "neighbourRadius", "neighbour radius [m]");
    maxTravel_ = input::readInRangeOrDefault
    (
        c, "maxTravel", SMALL, 1, 0.25, "travel per step [radii]"
    );

    try
    {
        cells_.reset(new cellLinkedList(context.domain, neighbourRadius_));
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(c)
            << "Entry 'neighbourRadius' in dictionary " << c.name() << ": "
            << err.what() << nl << exit(FatalIOError);
    }

    set_.add<std::int64_t>("neighbourCount", output, 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::ballistic::start()
{
    countNeighbours();
}


Foam::scalar Foam::slurry::particleModels::ballistic::maxDeltaT() const
{
    const vec3* v = set_.velocity();
    const std::size_t n = set_.size();
    double vmax2 = 0;

    #pragma omp parallel for reduction(max:vmax2) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        vmax2 = std::max(vmax2, v[i].squaredNorm());
    }

    // Also bound the distance fallen from rest in one step
    const double g = context_.gravity.norm();
    const double travel = maxTravel_*neighbourRadius_;
    double dt = VGREAT;
    if (vmax2 > 0)
    {
        dt = travel/std::sqrt(vmax2);
    }
    if (g > 0)
    {
        dt = std::min(dt, std::sqrt(2*travel/g));
    }
    return dt;
}


void Foam::slurry::particleModels::ballistic::evolve
(
    const scalar,
    const scalar dt
)
{
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    const std::size_t n = set_.size();
    const vec3 g = context_.gravity;
    const vec3 halfGdt2 = 0.5*g*dt*dt;
    const vec3 gdt = g*dt;

    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        x[i] += v[i]*dt + halfGdt2;
        v[i] += gdt;
    }

    reflect();
    countNeighbours();
}


void Foam::slurry::particleModels::ballistic::writeInfo(Ostream& os) const
{
    os  << "    model           " << typeName << nl
        << "    wallRestitution " << wallRestitution_ << nl
        << "    neighbourRadius " << neighbourRadius_ << nl
        << "    maxTravel       " << maxTravel_ << nl
        << "    search cells    "
        << cells_->nCellsPerAxis()[0] << " x "
        << cells_->nCellsPerAxis()[1] << " x "
        << cells_->nCellsPerAxis()[2] << nl;
}


// ************************************************************************* //
