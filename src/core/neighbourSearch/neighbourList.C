/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbourList.H"

#include <stdexcept>

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::neighbourList::build
(
    const cellLinkedList& cells,
    const vec3* x,
    std::size_t n
)
{
    if (n > std::size_t(UINT32_MAX))
    {
        throw std::length_error("neighbourList: more than 2^32 particles");
    }

    int nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif
    if (n < parallelThreshold)
    {
        nThreads = 1;
    }

    std::vector<std::vector<std::uint32_t>> buffers(nThreads);
    std::vector<std::size_t> counts(n);

    #pragma omp parallel num_threads(nThreads)
    {
        int t = 0;
        #ifdef _OPENMP
        t = omp_get_thread_num();
        #endif
        const std::size_t lo = n*t/nThreads;
        const std::size_t hi = n*(t + 1)/nThreads;
        std::vector<std::uint32_t>& buf = buffers[t];
        buf.clear();
        buf.reserve((hi - lo)*32);

        for (std::size_t i = lo; i < hi; ++i)
        {
            const std::size_t before = buf.size();
            cells.forNeighbours
            (
                i, x,
                [&buf](std::size_t j, const vec3&, double)
                {
                    buf.push_back(std::uint32_t(j));
                }
            );
            counts[i] = buf.size() - before;
        }
    }

    start_.resize(n + 1);
    start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        start_[i + 1] = start_[i] + counts[i];
    }

    neighbours_.resize(start_[n]);
    #pragma omp parallel num_threads(nThreads)
    {
        int t = 0;
        #ifdef _OPENMP
        t = omp_get_thread_num();
        #endif
        const std::size_t lo = n*t/nThreads;
        std::copy
        (
            buffers[t].begin(), buffers[t].end(),
            neighbours_.begin() + start_[lo]
        );
    }
}


// ************************************************************************* //
