/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::verletList

Description
    Full (both-ways) Verlet neighbour list with a skin (Verlet 1967): the
    pairs closer than cut-off + skin, in compressed-row form, kept while
    no particle has moved more than skin/2 since the build, so that every
    pair closer than the cut-off now is in the list.  The sweeps visit the
    stored pairs, take the current separation and skip those beyond the
    cut-off.

    Each row is sorted ascending: a sum over a row then visits the pairs
    within the cut-off in the same order whenever the list was built, so
    results do not depend on the build time (restarts stay bit-identical)
    nor on the thread count.

    needsBuild() tells whether the list still holds for the positions
    given (the same points, in the same order, as at the build): the
    caller rebuilds on a change it alone knows of (a permutation of the
    particles, a rotational wrap).  The separations are minimum-image, so
    a wrap across a periodic side of the domain is no displacement.

    Particles that need only the neighbours among the first nFirst (wall
    particles next to a fluid) get their rows from those of the first
    (the transpose: no search of their own, ascending by construction).

    A skin of 0 rebuilds at every call (needsBuild() is always true).  The
    skin is reduced where a periodic axis is shorter than two
    (cut-off + skin), the limit of the minimum image.

    Reference:
        Verlet, L. (1967). Phys. Rev. 159, 98-103.

    Free of OpenFOAM.

SourceFiles
    verletList.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_verletList_H
#define slurry_verletList_H

#include "cellLinkedList.H"
#include "threadBlocks.H"

#include <cstdint>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class verletList Declaration
\*---------------------------------------------------------------------------*/

class verletList
{
    // Private data

        domainBox domain_;
        double cutoff_;
        double skin_;

        //- Cells of width at least cut-off + skin
        cellLinkedList cells_;

        std::vector<std::size_t> start_;
        std::vector<std::uint32_t> neighbours_;

        //- Positions at the last build
        std::vector<vec3> x0_;

        bool built_;
        std::size_t nBuilds_;


    // Private member functions

        //- The skin that fits the periodic axes of the domain
        static double fittingSkin
        (
            const domainBox& domain,
            double cutoff,
            double skin
        );

        //- The rows of the first nFirst of the n particles, each thread's
        //  block of rows in its buffer (ascending), the count per row
        void searchRows
        (
            const vec3* x,
            const std::size_t n,
            const std::size_t nFirst,
            const threadBlocks& blocks,
            std::vector<std::vector<std::uint32_t>>& buffers,
            std::vector<std::size_t>& counts
        );

        //- The list from the rows of the first nFirst particles and their
        //  transpose (the rows of the others)
        void assembleRows
        (
            const std::size_t n,
            const std::size_t nFirst,
            const threadBlocks& blocks,
            std::vector<std::vector<std::uint32_t>>& buffers,
            std::vector<std::size_t>& counts
        );


public:

    // Constructors

        //- Throws std::invalid_argument as cellLinkedList does (a periodic
        //  axis shorter than two cut-offs, a cut-off not positive) or for
        //  a negative skin
        verletList(const domainBox& domain, double cutoff, double skin);


    // Edit

        //- Search all n particles of x within cut-off + skin; the rows
        //  of the particles from nFirst on list only the neighbours below
        //  nFirst (e.g. wall particles, which need the fluid only), taken
        //  from the rows of those (the pair test there)
        void build(const vec3* x, std::size_t n, std::size_t nFirst);

        void build(const vec3* x, std::size_t n)
        {
            build(x, n, n);
        }

        //- Force a build at the next needsBuild()
        void invalidate() { built_ = false; }


    // Query

        //- The list does not hold for the n positions x: not built, a
        //  different count, a zero skin, or a point displaced by more than
        //  skin/2 since the build
        bool needsBuild(const vec3* x, std::size_t n) const;


    // Access

        double cutoff() const { return cutoff_; }

        //- The skin in use (possibly reduced, see fittingSkin)
        double skin() const { return skin_; }

        //- Builds so far
        std::size_t nBuilds() const { return nBuilds_; }

        std::size_t size() const
        {
            return start_.empty() ? 0 : start_.size() - 1;
        }

        //- Number of (directed) pairs within cut-off + skin at the build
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
