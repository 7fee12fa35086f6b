/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::cellLinkedList

Description
    Cell-linked list over a domainBox: cells at least one cut-off wide,
    particles binned by a counting sort (O(N)), and a query that visits
    every particle within the cut-off of a point, across periodic seams.

    Periodic axes need a length of at least two cut-offs (minimum image).
    Along a periodic axis with three or more cells each neighbour cell
    carries the periodic shift of its image; with two cells (a thin
    periodic slab) the separation is folded by the minimum-image rule.
    Bounded axes clamp particles that drifted just outside into the edge
    cells, so a query never misses them.

    order() is the cell-sorted particle order: permuting a particleSet by it
    keeps neighbours close in memory, which matters more than SIMD width on
    a memory-bound neighbour loop.

    Free of OpenFOAM.

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_cellLinkedList_H
#define slurry_cellLinkedList_H

#include "domainBox.H"

#include <cstdint>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class cellLinkedList Declaration
\*---------------------------------------------------------------------------*/

class cellLinkedList
{
public:

    //- A neighbour cell of a cell, with the shift of its periodic image
    struct stencilCell
    {
        std::int64_t cell;
        vec3 shift;
    };


private:

    // Private data

        domainBox domain_;
        double cutoff_;
        std::array<std::int64_t, 3> nCells_;
        vec3 cellWidth_;

        //- Axes folded by the minimum-image rule (periodic, < 3 cells)
        std::array<bool, 3> fold_;

        //- Per cell: start index into sorted_ (size nCells + 1)
        std::vector<std::size_t> cellStart_;

        //- Particle indices grouped by cell
        std::vector<std::size_t> sorted_;

        //- Cell of each particle
        std::vector<std::int64_t> cellOf_;

        //- Neighbour cells of every cell (CSR)
        std::vector<std::size_t> stencilStart_;
        std::vector<stencilCell> stencil_;


    // Private member functions

        void buildStencils();


public:

    // Constructors

        //- Throws std::invalid_argument when a periodic axis is shorter
        //  than two cut-offs or the cut-off is not positive
        cellLinkedList(const domainBox& domain, double cutoff);


    // Access

        const domainBox& domain() const { return domain_; }
        double cutoff() const { return cutoff_; }
        std::int64_t nCells() const
        {
            return nCells_[0]*nCells_[1]*nCells_[2];
        }
        const std::array<std::int64_t, 3>& nCellsPerAxis() const
        {
            return nCells_;
        }

        //- Cell index of a position (clamped on bounded axes)
        std::int64_t cellIndex(const vec3& x) const;

        //- Particle indices in cell-sorted order
        const std::vector<std::size_t>& order() const { return sorted_; }


    // Edit

        //- Bin n particles
        void build(const vec3* x, std::size_t n);


    // Query

        //- Call f(j, d, r2) for every particle j != i with
        //  |d| < cutoff, d = x_i - x_j (minimum image), r2 = |d|^2
        template<class Visitor>
        void forNeighbours
        (
            std::size_t i,
            const vec3* x,
            Visitor&& f
        ) const;

        //- Call f(j, d, r2) for every binned particle j with |d| < cutoff
        //  of the point p, d = p - x_j (minimum image): a query from
        //  another set (p inside the domain, wrapped)
        template<class Visitor>
        void forNeighboursOfPoint
        (
            const vec3& p,
            const vec3* x,
            Visitor&& f
        ) const;
};


// * * * * * * * * * * * * * * * Template definitions  * * * * * * * * * * * //

template<class Visitor>
void cellLinkedList::forNeighboursOfPoint
(
    const vec3& p,
    const vec3* x,
    Visitor&& f
) const
{
    const double rc2 = cutoff_*cutoff_;
    const bool anyFold = fold_[0] || fold_[1] || fold_[2];
    const vec3& L = domain_.length();

    const std::int64_t c = cellIndex(p);
    for (std::size_t s = stencilStart_[c]; s < stencilStart_[c + 1]; ++s)
    {
        const stencilCell& sc = stencil_[s];
        const vec3 xs = p - sc.shift;
        for
        (
            std::size_t k = cellStart_[sc.cell];
            k < cellStart_[sc.cell + 1];
            ++k
        )
        {
            const std::size_t j = sorted_[k];
            vec3 d = xs - x[j];
            if (anyFold)
            {
                for (int a = 0; a < 3; ++a)
                {
                    if (fold_[a])
                    {
                        d[a] -= L[a]*std::nearbyint(d[a]/L[a]);
                    }
                }
            }
            const double r2 = d.squaredNorm();
            if (r2 < rc2)
            {
                f(j, d, r2);
            }
        }
    }
}


template<class Visitor>
void cellLinkedList::forNeighbours
(
    std::size_t i,
    const vec3* x,
    Visitor&& f
) const
{
    const vec3& xi = x[i];
    const double rc2 = cutoff_*cutoff_;
    const bool anyFold = fold_[0] || fold_[1] || fold_[2];
    const vec3& L = domain_.length();

    const std::int64_t c = cellOf_[i];
    for (std::size_t s = stencilStart_[c]; s < stencilStart_[c + 1]; ++s)
    {
        const stencilCell& sc = stencil_[s];
        const vec3 xs = xi - sc.shift;
        for
        (
            std::size_t k = cellStart_[sc.cell];
            k < cellStart_[sc.cell + 1];
            ++k
        )
        {
            const std::size_t j = sorted_[k];
            if (j == i)
            {
                continue;
            }
            vec3 d = xs - x[j];
            if (anyFold)
            {
                for (int a = 0; a < 3; ++a)
                {
                    if (fold_[a])
                    {
                        d[a] -= L[a]*std::nearbyint(d[a]/L[a]);
                    }
                }
            }
            const double r2 = d.squaredNorm();
            if (r2 < rc2)
            {
                f(j, d, r2);
            }
        }
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
