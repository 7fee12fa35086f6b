/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cellLinkedList.H"
#include "sizeGuard.H"

#include <sstream>

#include <algorithm>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::cellLinkedList::buildStencils()
{
    // Per axis: the neighbour cell coordinates of cell coordinate c and the
    // periodic shift (in box lengths) of each
    auto axisNeighbours =
        [this](int a, std::int64_t c, std::vector<std::int64_t>& cells,
               std::vector<int>& shifts)
    {
        cells.clear();
        shifts.clear();
        const std::int64_t n = nCells_[a];
        if (n == 1)
        {
            cells.push_back(0);
            shifts.push_back(0);
            return;
        }
        if (fold_[a])
        {
            // Two periodic cells: both, separation folded later
            cells.push_back(0);
            cells.push_back(1);
            shifts.push_back(0);
            shifts.push_back(0);
            return;
        }
        for (int o = -1; o <= 1; ++o)
        {
            std::int64_t cc = c + o;
            int shift = 0;
            if (domain_.periodic(a))
            {
                if (cc < 0) { cc += n; shift = -1; }
                if (cc >= n) { cc -= n; shift = 1; }
            }
            else if (cc < 0 || cc >= n)
            {
                continue;
            }
            cells.push_back(cc);
            shifts.push_back(shift);
        }
    };

    const std::int64_t nTotal = nCells();
    stencilStart_.assign(nTotal + 1, 0);
    stencil_.clear();
    stencil_.reserve(nTotal*(domain_.dimension() == 2 ? 9 : 27));

    std::vector<std::int64_t> cx, cy, cz;
    std::vector<int> sx, sy, sz;
    const vec3& L = domain_.length();

    for (std::int64_t k = 0; k < nCells_[2]; ++k)
    {
        axisNeighbours(2, k, cz, sz);
        for (std::int64_t j = 0; j < nCells_[1]; ++j)
        {
            axisNeighbours(1, j, cy, sy);
            for (std::int64_t i = 0; i < nCells_[0]; ++i)
            {
                axisNeighbours(0, i, cx, sx);
                const std::int64_t cell = i + nCells_[0]*(j + nCells_[1]*k);
                stencilStart_[cell] = stencil_.size();
                for (std::size_t c = 0; c < cz.size(); ++c)
                {
                    for (std::size_t b = 0; b < cy.size(); ++b)
                    {
                        for (std::size_t a = 0; a < cx.size(); ++a)
                        {
                            stencil_.push_back
                            ({
                                cx[a] + nCells_[0]*(cy[b] + nCells_[1]*cz[c]),
                                vec3(sx[a]*L[0], sy[b]*L[1], sz[c]*L[2])
                            });
                        }
                    }
                }
            }
        }
    }
    stencilStart_[nTotal] = stencil_.size();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::cellLinkedList::cellLinkedList
(
    const domainBox& domain,
    double cutoff
)
:
    domain_(domain),
    cutoff_(cutoff),
    nCells_{1, 1, 1},
    cellWidth_(domain.length()),
    fold_{false, false, false}
{
    if (!(cutoff > 0))
    {
        throw std::invalid_argument
        (
            "neighbour search cut-off must be positive, got "
          + std::to_string(cutoff)
        );
    }

    for (int a = 0; a < domain_.dimension(); ++a)
    {
        const double L = domain_.length()[a];
        if (!(L > 0))
        {
            throw std::invalid_argument
            (
                "domain length along axis " + std::to_string(a)
              + " must be positive"
            );
        }
        if (domain_.periodic(a) && L < 2*cutoff)
        {
            throw std::invalid_argument
            (
                "periodic axis " + std::to_string(a) + " is "
              + std::to_string(L) + " long, shorter than two cut-offs ("
              + std::to_string(2*cutoff) + "): minimum image undefined"
            );
        }
        nCells_[a] = std::max<std::int64_t>(1, std::int64_t(L/cutoff));
        cellWidth_[a] = L/nCells_[a];
        fold_[a] = domain_.periodic(a) && nCells_[a] < 3;
    }

    // Refuse a grid the machine cannot hold (a cut-off far below the
    // domain's size) before allocating it (16 bytes a cell at least)
    double nCells = 1;
    for (int a = 0; a < domain_.dimension(); ++a)
    {
        nCells *= std::max(1.0, domain_.length()[a]/cutoff);
    }
    const std::string tooMany = input::sizeProblem(nCells, 16, "cells");
    if (!tooMany.empty())
    {
        std::ostringstream os;
        os.precision(3);
        os  << "cells of " << cutoff << " m over the domain: " << tooMany
            << "; the cut-off, set by the particle spacing or size, is too"
            << " small for the domain";
        throw std::invalid_argument(os.str());
    }

    buildStencils();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::int64_t Foam::slurry::cellLinkedList::cellIndex(const vec3& x) const
{
    std::int64_t c[3] = {0, 0, 0};
    for (int a = 0; a < domain_.dimension(); ++a)
    {
        double s = (x[a] - domain_.min()[a])/cellWidth_[a];
        std::int64_t ci = std::isfinite(s) ? std::int64_t(std::floor(s)) : 0;
        if (domain_.periodic(a))
        {
            ci %= nCells_[a];
            if (ci < 0) ci += nCells_[a];
        }
        c[a] = std::min<std::int64_t>(std::max<std::int64_t>(ci, 0), nCells_[a] - 1);
    }
    return c[0] + nCells_[0]*(c[1] + nCells_[1]*c[2]);
}


void Foam::slurry::cellLinkedList::build(const vec3* x, std::size_t n)
{
    const std::int64_t nTotal = nCells();
    cellOf_.resize(n);

    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        cellOf_[i] = cellIndex(x[i]);
    }

    // Counting sort: stable, so equal cells keep their particle order
    cellStart_.assign(nTotal + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        ++cellStart_[cellOf_[i] + 1];
    }
    for (std::int64_t c = 0; c < nTotal; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    sorted_.resize(n);
    std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
    {
        sorted_[fill[cellOf_[i]]++] = i;
    }
}


// ************************************************************************* //
