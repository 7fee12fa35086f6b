/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The particles of the DEM model at the start: their radii and
    materials checked and completed with the set's defaults, and the
    neighbour search's skin and cells sized from the radii.

\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Largest number of cells of the neighbour search (each cell stores a
//  27-cell stencil, 864 bytes)
constexpr double maxSearchCells = 50000;

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::checkParticles()
{
    const std::size_t n = set_.size();
    double* R = set_.get<double>("radius").begin();
    std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    vec3* w = set_.get<vec3>("angularVelocity").begin();
    const std::int64_t* id = set_.id();

    for (std::size_t i = 0; i < n; ++i)
    {
        // A radius absent from the start state is the set's default; a
        // stored one must be valid (0 is not 'unset')
        const bool given = !std::isnan(R[i]);
        if (!given && settings_.defaultRadius > 0)
        {
            R[i] = settings_.defaultRadius;
        }
        if (!(R[i] > 0) || !std::isfinite(R[i]))
        {
            FatalErrorInFunction
                << "Particle " << id[i] << " of set '" << set_.name().c_str()
                << "' has "
                << (
                       given
                     ? std::string("radius ") + Foam::name(R[i])
                     + " in the start state: it must be > 0 and finite"
                     : std::string("no radius: no radius is given")
                   ).c_str()
                << "." << nl << "Give the radius in the start state"
                << " (system/fillDict: scalarFields { radius ...; }) or as"
                << " 'radius' in the dictionary '" << set_.name().c_str()
                << "' of " << demDict_.dictionary::name() << nl << exit(FatalError);
        }
        if (mat[i] < 0)
        {
            mat[i] = settings_.defaultMaterial;
        }
        if (mat[i] >= table_.size() || !table_.hasDensity(label(mat[i])))
        {
            FatalErrorInFunction
                << "Particle " << id[i] << " of set '" << set_.name().c_str()
                << "' has material " << mat[i] << ", which is "
                << (mat[i] >= table_.size() ? "not" : "not a particle")
                << " material of " << demDict_.dictionary::name()
                << " (materials with a density, numbered from 0 in the"
                << " order " << flatOutput(table_.names()) << ")" << nl
                << exit(FatalError);
        }
        if (dim_ == 2)
        {
            w[i][0] = 0;
            w[i][1] = 0;
        }
    }
}


void Foam::slurry::particleModels::dem::sizeSearch()
{
    const std::size_t n = set_.size();
    const double* R = set_.get<double>("radius").begin();
    Rmin_ = VGREAT;
    Rmax_ = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Rmin_ = min(Rmin_, R[i]);
        Rmax_ = max(Rmax_, R[i]);
    }
    if (n == 0)
    {
        Rmin_ = Rmax_ = max(settings_.defaultRadius, SMALL);
    }

    // (with lubrication the list holds the pairs within its reach too)
    const double reach = lubrication_.reach(Rmax_);
    skin_ = settings_.skin > 0 ? settings_.skin : 0.2*Rmax_ + reach;
    if (!(skin_ > 1.5*reach))
    {
        FatalIOErrorInFunction(demDict_)
            << "Entry 'skin' in dictionary " << demDict_.name() << ": "
            << skin_ << " m is too thin for the lubrication's reach of "
            << reach << " m (hOuter times the largest radius): give at"
            << " least " << 1.5*reach << " m, or leave it out" << nl
            << exit(FatalIOError);
    }

    // Cells at least 2 Rmax + skin wide, enlarged in a large, sparse
    // domain so that the stencils stay small
    const domainBox& box = context_.domain;
    cellSize_ = 2*Rmax_ + skin_;
    double volume = 1;
    double periodicLimit = VGREAT;
    for (int a = 0; a < dim_; ++a)
    {
        volume *= box.length()[a];
        if (box.periodic(a))
        {
            periodicLimit = min(periodicLimit, 0.5*box.length()[a]);
        }
    }
    const double cells = volume/std::pow(cellSize_, dim_);
    if (cells > maxSearchCells)
    {
        cellSize_ = max
        (
            cellSize_,
            min(periodicLimit, std::pow(volume/maxSearchCells, 1.0/dim_))
        );
    }
    if (cellSize_ > periodicLimit*(1 + 1e-12))
    {
        FatalErrorInFunction
            << "Particle set '" << set_.name().c_str() << "' ("
            << demDict_.dictionary::name() << "): the neighbour"
            << " search needs 2 max(radius) + skin = " << cellSize_
            << " m, more than half of a periodic length of the domain"
            << " (" << 2*periodicLimit << " m): enlarge the domain" << nl
            << exit(FatalError);
    }
}


void Foam::slurry::particleModels::dem::initialiseParticles()
{
    checkParticles();
    sizeSearch();
    measureWalls();
}


// ************************************************************************* //
