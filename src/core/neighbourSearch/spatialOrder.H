/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::spatialOrder

Description
    The order of particles along a Hilbert curve through the cells of a
    grid over a domainBox (order(), for particleSet::permute).

    Along the curve consecutive cells are face neighbours and every
    aligned block of 2^k cells per axis is one stretch of it, so most
    neighbours of a particle end up a few places away in memory (the
    median partner distance in a dense bed is some ten particles, against
    some hundred in the row-major cell order of cellLinkedList::order()),
    at the price of a tail of far partners across the curve's jumps.
    Closer is not faster everywhere: the DEM pair sweep runs faster in
    row-major order, whose far partners advance in a few regular bands
    that the hardware prefetchers follow (dem.H, 'Memory order').

    The index of a cell is computed with Skilling's transpose algorithm
    (Skilling, J. (2004). Programming the Hilbert curve. AIP Conference
    Proceedings 707, 381-387), in 2D or 3D, with as many bits per axis as
    the largest cell count needs (at most 21 in 3D: the index fits 64
    bits; finer grids are coarsened to that).

    Cells: per axis floor(L/width) of them (at least one), positions
    wrapped on periodic axes and clamped into the edge cells on bounded
    ones, like cellLinkedList.  Particles of one cell keep their current
    order, so order() is a deterministic function of the positions and
    the current order (the thread count does not enter): applied at
    deterministic steps it keeps runs and restarts reproducible.

    Free of OpenFOAM.

SourceFiles
    spatialOrder.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_spatialOrder_H
#define slurry_spatialOrder_H

#include "domainBox.H"

#include <cstdint>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class spatialOrder Declaration
\*---------------------------------------------------------------------------*/

class spatialOrder
{
    // Private data

        domainBox domain_;
        std::array<std::int64_t, 3> nCells_;
        vec3 cellWidth_;

        //- Bits per axis of the curve's grid (2^bits >= every nCells_)
        int bits_;


public:

    //- Most bits per axis: dimension*bits <= 64
    static int maxBits(const int dimension)
    {
        return dimension == 2 ? 32 : 21;
    }

    //- Hilbert index of the grid point c[0, dimension), each coordinate
    //  below 2^bits (bits in [1, maxBits(dimension)]): a bijection of the
    //  2^(dimension*bits) points onto [0, 2^(dimension*bits)) in which
    //  consecutive indices are face neighbours
    static std::uint64_t hilbertIndex
    (
        const std::uint32_t* c,
        int dimension,
        int bits
    );

    //- Whether order is 0, 1, ..., n - 1
    static bool isIdentity(const std::vector<std::size_t>& order);


    // Constructors

        //- Cells at least width wide (width > 0, else
        //  std::invalid_argument)
        spatialOrder(const domainBox& domain, double width);


    // Access

        const std::array<std::int64_t, 3>& nCellsPerAxis() const
        {
            return nCells_;
        }
        int bits() const { return bits_; }

        //- Hilbert index of the cell of a position
        std::uint64_t key(const vec3& x) const;

        //- The permutation that sorts n particles at x by key, ties in
        //  index order: new[i] = old[order[i]] (particleSet::permute)
        std::vector<std::size_t> order(const vec3* x, std::size_t n) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
