/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::neighbourList

Description
    Full (both-ways) neighbour list in compressed-row form, built from a
    cellLinkedList with OpenMP: each thread searches a contiguous block of
    particles into its own buffer, the buffers are then joined, so the
    search runs once and the result does not depend on the thread count.

    Full lists let every particle gather its own sum (no scattered writes,
    no atomics), as the SPH and DEM sweeps do.

    Free of OpenFOAM.

SourceFiles
    neighbourList.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_neighbourList_H
#define slurry_neighbourList_H

#include "cellLinkedList.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class neighbourList Declaration
\*---------------------------------------------------------------------------*/

class neighbourList
{
    // Private data

        std::vector<std::size_t> start_;
        std::vector<std::uint32_t> neighbours_;


public:

    // Edit

        //- Search all n particles of x (cells must be built on x)
        void build(const cellLinkedList& cells, const vec3* x, std::size_t n);


    // Access

        std::size_t size() const
        {
            return start_.empty() ? 0 : start_.size() - 1;
        }

        //- Number of (directed) pairs
        std::size_t nPairs() const { return neighbours_.size(); }

        std::size_t begin(std::size_t i) const { return start_[i]; }
        std::size_t end(std::size_t i) const { return start_[i + 1]; }
        std::size_t count(std::size_t i) const
        {
            return start_[i + 1] - start_[i];
        }
        std::uint32_t operator[](std::size_t k) const
        {
            return neighbours_[k];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
