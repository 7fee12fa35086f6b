/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::threadBlocks

Description
    The split of a loop over n items into one contiguous block per thread
    of an OpenMP parallel region: thread t of T takes [n t/T, n (t+1)/T),
    so the partition depends on n and T only (a loop that gathers its
    results by block adds them in the same order for the same T).
    Plain C++ (no OpenFOAM), for the hot loops.

Usage
    \verbatim
        const threadBlocks blocks(n, threadBlocks::threadsFor(n, threshold));
        #pragma omp parallel num_threads(blocks.nThreads())
        {
            const int t = threadBlocks::thread();
            for (std::size_t i = blocks.begin(t); i < blocks.end(t); ++i)
            {
                ...
            }
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef slurry_threadBlocks_H
#define slurry_threadBlocks_H

#include <cstddef>

#ifdef _OPENMP
    #include <omp.h>
#endif

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class threadBlocks Declaration
\*---------------------------------------------------------------------------*/

class threadBlocks
{
    // Private data

        //- Number of items
        std::size_t n_;

        //- Number of threads (blocks)
        int nThreads_;


public:

    // Constructors

        //- The n items in nThreads blocks
        threadBlocks(const std::size_t n, const int nThreads)
        :
            n_(n),
            nThreads_(nThreads)
        {}


    // Static functions

        //- Every OpenMP thread (omp_get_max_threads), or one for a loop
        //  over fewer than threshold items
        static int threadsFor(const std::size_t n, const std::size_t threshold)
        {
            int nt = 1;
            #ifdef _OPENMP
            nt = omp_get_max_threads();
            #endif
            return n < threshold ? 1 : nt;
        }

        //- The calling thread's index in its parallel region (0 outside)
        static int thread()
        {
            #ifdef _OPENMP
            return omp_get_thread_num();
            #else
            return 0;
            #endif
        }


    // Access

        int nThreads() const { return nThreads_; }

        //- First item of the block of thread t
        std::size_t begin(const int t) const
        {
            return n_*std::size_t(t)/std::size_t(nThreads_);
        }

        //- One past the last item of the block of thread t
        std::size_t end(const int t) const
        {
            return n_*std::size_t(t + 1)/std::size_t(nThreads_);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
