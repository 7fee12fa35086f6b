/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphNeighbourSearch.H"
#include "vectorString.H"

#include <algorithm>
#include <chrono>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphNeighbourSearch::placeImages
(
    const vec3* x,
    const std::size_t nF
)
{
    const std::size_t nFI = images_.nFluid();
    const std::size_t nFA = nF + nFI;
    dummies_.placeImages(images_);

    const std::vector<vec3>& wx = dummies_.positions();
    allX_.resize(nFA + wx.size());
    vec3* all = allX_.data();
    #pragma omp parallel for schedule(static) if(nF >= parallelThreshold)
    for (std::size_t i = 0; i < nF; ++i)
    {
        all[i] = x[i];
    }
    if (nFI > 0)
    {
        images_.fluidImagePositions(x, all + nF);
    }
    std::copy(wx.begin(), wx.end(), all + nFA);
}


void Foam::slurry::sphNeighbourSearch::checkImages(const std::size_t nF) const
{
    // The images within 2h of the sector must lie in the domain (those of
    // the skin beyond it are binned in the edge cells)
    const sectorPeriodicity& sector = *images_.sector();
    const std::size_t nFA = nF + images_.nFluid();
    const std::size_t nW = dummies_.size();
    for (std::size_t k = nF; k < allX_.size(); ++k)
    {
        if
        (
            (k < nFA || k >= nFA + nW)
         && !domain_.contains(allX_[k])
         && sector.distanceToSector(allX_[k]) < 2*h_
        )
        {
            FatalIOErrorInFunction(dict_)
                << "The image across the seam of rotational periodicity"
                << " of a particle lies at "
                << vectorString(allX_[k]).c_str()
                << ", outside the domain of constant/sphDemProperties:"
                << " the domain must hold the sector and 2h = " << 2*h_
                << " m beyond its seams (and the walls' dummies)" << nl
                << exit(FatalIOError);
        }
    }
}


void Foam::slurry::sphNeighbourSearch::build
(
    const vec3* x,
    const std::int64_t* id,
    const std::size_t nF
)
{
    // Images of the particles to 2h + skin from the sector: with no
    // particle moving more than skin/2 before the next build, they hold
    // every image within 2h of it until then
    const scalar rc = 2*h_ + list_->skin();
    images_.choose
    (
        x, nF, dummies_.positions().data(), dummies_.size(), rc
    );
    dummies_.resizeForImages(images_);

    placeImages(x, nF);

    if (images_.sector())
    {
        checkImages(nF);
    }

    try
    {
        // (dummies need only their fluid neighbours: the wall pass)
        list_->build(allX_.data(), allX_.size(), nF + images_.nFluid());
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(dict_)
            << "Neighbour search: " << err.what() << nl << exit(FatalIOError);
    }
    listIds_.assign(id, id + nF);
    rebuild_ = false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sphNeighbourSearch::sphNeighbourSearch
(
    const domainBox& domain,
    const scalar h,
    const scalar skinByH,
    const dictionary& dict,
    dummyWalls& dummies,
    sphSectorImages& images
)
:
    domain_(domain),
    h_(h),
    dict_(dict),
    dummies_(dummies),
    images_(images),
    rebuild_(true),
    nSearches_(0),
    searchSeconds_(0)
{
    try
    {
        list_.reset(new verletList(domain, 2*h, skinByH*h));
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(dict)
            << "Neighbour search with support 2h = " << 2*h << " m: "
            << err.what() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::sphNeighbourSearch::search
(
    const vec3* x,
    const std::int64_t* id,
    const std::size_t nF
)
{
    const auto t0 = std::chrono::steady_clock::now();

    // Kept if no particle was permuted (the solver's sorting) or wrapped
    // into the sector, and none moved more than skin/2 since the build
    bool rebuild =
        rebuild_
     || listIds_.size() != nF
     || !std::equal(id, id + nF, listIds_.begin());
    if (!rebuild)
    {
        placeImages(x, nF);
        rebuild = list_->needsBuild(allX_.data(), allX_.size());
    }
    if (rebuild)
    {
        build(x, id, nF);
    }

    ++nSearches_;
    searchSeconds_ +=
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
}


// ************************************************************************* //
