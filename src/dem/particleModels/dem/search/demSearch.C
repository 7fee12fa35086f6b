/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The contact search of the DEM model: the pair list (pairContactList,
    with the images across the seams of a sector), the per-particle and
    per-pair constants of a build, and the reordering of the set.

    Memory order: by default the solver sorts the set by cell every
    sortInterval steps (cutoff()).  With reorderInterval N > 0 the model
    orders it itself instead: every N DEM steps (counted from the run's
    first step and kept in checkpoints), at the start of the step, it
    permutes the set into the row-major order of the search cells
    (reorderOrder cell) or along a Hilbert curve through them (hilbert,
    spatialOrder.H), skipping a permutation that changes nothing (a bed
    at rest), and rebuilds the lists.  The step indices are fixed and the
    order depends only on the positions and the previous order, so runs
    stay independent of the thread count and restarts bit-identical.  (A
    fixed interval, not the displacement-triggered rebuilds: those depend
    on when the lists were last built, which a restart changes, and a
    settled bed has none.)  A reordering changes which partner is the
    first of a pair and so the order of the force sums: a reordered run
    equals one without reordering up to round-off
    (tests/regression/demRestart).  A set coupled to a fluid
    (sphDemCoupling's fields on it) is not reordered by the model, as the
    coupling keeps particle indices from before the DEM step to after it.

    Which order is fastest (tests/benchmarks/dem, 1 thread, settled bed):
    not the most local one.  At 45 000 spheres the pair sweep ran about
    4 % slower in Hilbert order than in row-major cell order, and about
    10 % faster in the bed's initial order, sorted by height; at 200 000,
    Hilbert was 25 % slower than row-major and sorting by height no
    better.  Partners in row-major order lie in a few bands a cell row
    and a cell plane ahead that advance with the particle, which the
    hardware prefetchers can follow, while the Hilbert curve's jumps are
    irregular (the likely reason: the virtual machine of the measurements
    has no hardware counters to confirm it).  Hence the default: no
    reordering by the model.

    Contact search: a Verlet list of the pairs closer than the sum of
    their radii plus a skin (pairContactList), built with the cell-linked
    list and rebuilt when a particle has moved half the skin (or a wall
    has moved the skin minus the largest particle displacement near it),
    with a list of candidate walls and triangles per particle built at the
    same time.  Each step every listed pair that may touch (its gap at the
    build exceeds twice the largest displacement since: surely apart, and
    skipped) is evaluated once, a SIMD pack of touching pairs at a time
    (contactKernelBatch.H: two with SSE2, four with AVX); on one thread the force is added to both partners
    at once, on several it is stored per pair and every particle gathers
    its own sum (no scattered writes, no atomics).  Either way a particle
    adds the same numbers in the same order (ascending partner), which
    depends neither on the rebuild times nor on the thread count: runs are
    bit-identical for any number of threads, and restarts bit-identical.
    Contact histories are kept by particle id
    (and by wall and feature), carried over rebuilds, reorderings and
    restarts, and saved in checkpoints as the state sets <set>.demContacts
    (the pairs with a history) and <set>.demWallContacts.

\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "spatialOrder.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::makeCells()
{
    if (cells_)
    {
        return;
    }
    try
    {
        cells_.reset(new cellLinkedList(context_.domain, cellSize_));
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction
            << "Neighbour search of set '" << set_.name().c_str()
            << "' with cells of " << cellSize_ << " m: " << err.what()
            << nl << exit(FatalError);
    }
}


void Foam::slurry::particleModels::dem::setMasses()
{
    const std::size_t n = set_.size();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* mat = set_.get<std::int64_t>("material").begin();

    // (the masses of the images too, for the pair sweep)
    const std::size_t nImages = images_ ? images_->nImages() : 0;
    mass_.resize(n + nImages);
    invMass_.resize(n);
    invInertia_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double rho = table_.material(label(mat[i])).density;
        const double m = 4.0/3.0*granular::demPi*R[i]*R[i]*R[i]*rho;
        mass_[i] = m;
        invMass_[i] = 1/m;
        invInertia_[i] = 1/(0.4*m*R[i]*R[i]);
    }
    if (images_)
    {
        images_->copyImages(mass_.data());
    }
}


void Foam::slurry::particleModels::dem::setPairStatics
(
    const vec3* xAll,
    const double* Rall
)
{
    const std::size_t n = set_.size();
    const std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    const std::size_t np = pairs_.size();
    const std::uint32_t* I = pairs_.first();
    const std::uint32_t* J = pairs_.second();
    const std::size_t nMat = std::size_t(table_.size());
    vec3* S = pairs_.tangentialOverlap();
    vec3* M = pairs_.rollingTorque();
    pairStatic_.resize(np);
    for (std::size_t k = 0; k < np; ++k)
    {
        const std::uint32_t i = I[k];
        const std::uint32_t j = J[k];
        const std::uint32_t js = j < n ? j : images_->source(j - n);
        pairStatic_[k].coeffs =
            std::uint32_t(std::size_t(mat[i])*nMat + std::size_t(mat[js]));
        vec3 d = xAll[i] - xAll[j];
        image_.fold(d);
        const double Rsum = Rall[i] + Rall[j];
        const double gap = d.norm() - Rsum;
        float g = float(gap);
        if (double(g) > gap)
        {
            g = std::nextafter(g, -HUGE_VALF);
        }
        pairStatic_[k].gap = g;

        // A pair apart now (the sweep's test) has no history: the next
        // sweep, at these positions, would reset it; so a pair that the
        // sweep skips while it is surely apart has none either
        if (!(d.squaredNorm() < Rsum*Rsum))
        {
            S[k].setZero();
            M[k].setZero();
        }
    }
}


void Foam::slurry::particleModels::dem::rebuild(const bool reindexed)
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* id = set_.id();

    makeCells();

    const double* Rall = R;
    const vec3* xAll = x;
    if (images_)
    {
        // The images within the search's reach of the sector
        images_->choose(x, n, 2*Rmax_ + skin_);
        images_->copy(R, imageR_);
        xAll = images_->x();
        Rall = imageR_.data();
        pairs_.build
        (
            *cells_, xAll, Rall, id, n, skin_,
            granular::pairContactList::imageSet(*images_)
        );
    }
    else
    {
        pairs_.build(*cells_, x, R, id, n, skin_);
    }
    if (reindexed || !wallContacts_.indexed())
    {
        wallContacts_.index(id, n, walls_.size());
    }
    buildWallCandidates();

    xBuild_.assign(x, x + n);
    maxDisplacement_ = 0;
    poseBuild_ = pose_;

    setMasses();
    setPairStatics(xAll, Rall);

    pairTouch_.assign(pairs_.size(), 1);
    pairForce_.clear();
    pairTorqueI_.clear();
    pairTorqueJ_.clear();
}

void Foam::slurry::particleModels::dem::reorder()
{
    // The search cells in their row-major order (the solver's sorting), or
    // along a Hilbert curve through them
    const std::size_t n = set_.size();
    std::vector<std::size_t> order;
    if (settings_.reorderHilbert)
    {
        order = spatialOrder(context_.domain, cellSize_).order
        (
            set_.position(), n
        );
    }
    else
    {
        cells_->build(set_.position(), n);
        order = cells_->order();
    }
    if (spatialOrder::isIdentity(order))
    {
        return;
    }

    // Every field of the set moves (ids included); the contact lists
    // find their histories again by id
    set_.permute(order);
    rebuild(true);
}


// ************************************************************************* //
