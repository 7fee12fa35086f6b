/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "verletList.H"
#include "threadBlocks.H"

#include <algorithm>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

double Foam::slurry::verletList::fittingSkin
(
    const domainBox& domain,
    double cutoff,
    double skin
)
{
    if (!(skin >= 0))
    {
        throw std::invalid_argument
        (
            "Verlet skin must not be negative, got " + std::to_string(skin)
        );
    }
    // The minimum image needs periodic axes of two (cut-off + skin) at
    // least (a margin against round-off: cellLinkedList tests the same)
    for (int a = 0; a < domain.dimension(); ++a)
    {
        if (domain.periodic(a))
        {
            const double room = (1 - 1e-9)*0.5*domain.length()[a] - cutoff;
            skin = std::min(skin, std::max(room, 0.0));
        }
    }
    return skin;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::verletList::verletList
(
    const domainBox& domain,
    double cutoff,
    double skin
)
:
    domain_(domain),
    cutoff_(cutoff),
    skin_(fittingSkin(domain, cutoff, skin)),
    cells_(domain, cutoff + skin_),
    built_(false),
    nBuilds_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::verletList::searchRows
(
    const vec3* x,
    const std::size_t n,
    const std::size_t nFirst,
    const threadBlocks& blocks,
    std::vector<std::vector<std::uint32_t>>& buffers,
    std::vector<std::size_t>& counts
)
{
    // (sized for the rows of the last build: no growth on the way)
    const std::size_t perRow =
        (x0_.empty() ? 48 : neighbours_.size()/x0_.size()) + 8;
    #pragma omp parallel num_threads(blocks.nThreads())
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);
        std::vector<std::uint32_t>& buf = buffers[t];
        buf.clear();
        buf.reserve((hi - lo)*perRow);

        for (std::size_t i = lo; i < hi; ++i)
        {
            const std::size_t before = buf.size();
            cells_.forNeighbours
            (
                i, x,
                [&buf](std::size_t j, const vec3&, double)
                {
                    buf.push_back(std::uint32_t(j));
                }
            );
            // Ascending: the order of a row's sum is that of the indices,
            // whatever the cells at the build
            std::sort(buf.begin() + before, buf.end());
            counts[i] = buf.size() - before;
        }
    }
}


void Foam::slurry::verletList::assembleRows
(
    const std::size_t n,
    const std::size_t nFirst,
    const threadBlocks& blocks,
    std::vector<std::vector<std::uint32_t>>& buffers,
    std::vector<std::size_t>& counts
)
{
    const int nThreads = blocks.nThreads();
    // Rows of the others: the first particles that list them (the
    // transpose, ascending by construction; no search of their own)
    for (int t = 0; t < nThreads; ++t)
    {
        for (const std::uint32_t j : buffers[t])
        {
            if (j >= nFirst)
            {
                ++counts[j];
            }
        }
    }

    start_.resize(n + 1);
    start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        start_[i + 1] = start_[i] + counts[i];
    }

    if (nThreads == 1)
    {
        // (one buffer: it is the list)
        neighbours_.swap(buffers[0]);
        neighbours_.resize(start_[n]);
    }
    else
    {
        neighbours_.resize(start_[n]);
        #pragma omp parallel num_threads(nThreads)
        {
            const int t = threadBlocks::thread();
            const std::size_t lo = blocks.begin(t);
            std::copy
            (
                buffers[t].begin(), buffers[t].end(),
                neighbours_.begin() + start_[lo]
            );
        }
    }
    if (nFirst < n)
    {
        std::vector<std::size_t> fill(start_.begin() + nFirst, start_.end() - 1);
        for (std::size_t i = 0; i < nFirst; ++i)
        {
            for (std::size_t k = start_[i]; k < start_[i + 1]; ++k)
            {
                const std::uint32_t j = neighbours_[k];
                if (j >= nFirst)
                {
                    neighbours_[fill[j - nFirst]++] = std::uint32_t(i);
                }
            }
        }
    }
}


void Foam::slurry::verletList::build
(
    const vec3* x,
    std::size_t n,
    std::size_t nFirst
)
{
    if (n > std::size_t(UINT32_MAX))
    {
        throw std::length_error("verletList: more than 2^32 particles");
    }

    cells_.build(x, n);

    nFirst = std::min(nFirst, n);

    const threadBlocks blocks
    (
        nFirst, threadBlocks::threadsFor(n, neighbourThreshold)
    );
    const int nThreads = blocks.nThreads();

    // Rows of the first nFirst particles: searched, each thread a
    // contiguous block into its own buffer
    std::vector<std::vector<std::uint32_t>> buffers(nThreads);
    std::vector<std::size_t> counts(n, 0);
    searchRows(x, n, nFirst, blocks, buffers, counts);
    assembleRows(n, nFirst, blocks, buffers, counts);

    x0_.assign(x, x + n);
    built_ = true;
    ++nBuilds_;
}


bool Foam::slurry::verletList::needsBuild
(
    const vec3* x,
    std::size_t n
) const
{
    if (!built_ || !(skin_ > 0) || n != x0_.size())
    {
        return true;
    }

    const vec3* x0 = x0_.data();
    const domainBox& box = domain_;
    double d2 = 0;
    #pragma omp parallel for reduction(max:d2) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        d2 = std::max(d2, box.separation(x[i], x0[i]).squaredNorm());
    }
    return d2 > 0.25*skin_*skin_;
}


// ************************************************************************* //
