/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "spatialOrder.H"

#include <algorithm>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

std::uint64_t Foam::slurry::spatialOrder::hilbertIndex
(
    const std::uint32_t* c,
    const int dimension,
    const int bits
)
{
    // Skilling (2004), AxestoTranspose: the coordinates become the
    // 'transposed' index, whose bits interleaved (most significant first)
    // are the Hilbert index
    std::uint32_t X[3] = {c[0], c[1], dimension == 3 ? c[2] : 0u};
    const int n = dimension;
    const std::uint32_t M = std::uint32_t(1) << (bits - 1);

    // Inverse undo
    for (std::uint32_t Q = M; Q > 1; Q >>= 1)
    {
        const std::uint32_t P = Q - 1;
        for (int i = 0; i < n; ++i)
        {
            if (X[i] & Q)
            {
                X[0] ^= P;                          // invert
            }
            else
            {
                const std::uint32_t t = (X[0] ^ X[i]) & P;
                X[0] ^= t;                          // exchange
                X[i] ^= t;
            }
        }
    }

    // Gray encode
    for (int i = 1; i < n; ++i)
    {
        X[i] ^= X[i - 1];
    }
    std::uint32_t t = 0;
    for (std::uint32_t Q = M; Q > 1; Q >>= 1)
    {
        if (X[n - 1] & Q)
        {
            t ^= Q - 1;
        }
    }
    for (int i = 0; i < n; ++i)
    {
        X[i] ^= t;
    }

    std::uint64_t h = 0;
    for (int b = bits - 1; b >= 0; --b)
    {
        for (int i = 0; i < n; ++i)
        {
            h = (h << 1) | ((X[i] >> b) & 1u);
        }
    }
    return h;
}


bool Foam::slurry::spatialOrder::isIdentity
(
    const std::vector<std::size_t>& order
)
{
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        if (order[i] != i)
        {
            return false;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::spatialOrder::spatialOrder
(
    const domainBox& domain,
    const double width
)
:
    domain_(domain),
    nCells_{1, 1, 1},
    cellWidth_(domain.length()),
    bits_(1)
{
    if (!(width > 0) || !std::isfinite(width))
    {
        throw std::invalid_argument
        (
            "spatial order: cell width must be positive, got "
          + std::to_string(width)
        );
    }

    const int dim = domain_.dimension();
    const std::int64_t most = std::int64_t(1) << maxBits(dim);
    std::int64_t largest = 1;
    for (int a = 0; a < dim; ++a)
    {
        const double L = domain_.length()[a];
        const double cells = L > 0 ? std::floor(L/width) : 1;
        nCells_[a] = std::int64_t(std::min(std::max(cells, 1.0), double(most)));
        cellWidth_[a] = L > 0 ? L/nCells_[a] : 1;
        largest = std::max(largest, nCells_[a]);
    }
    while ((std::int64_t(1) << bits_) < largest)
    {
        ++bits_;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::uint64_t Foam::slurry::spatialOrder::key(const vec3& x) const
{
    const int dim = domain_.dimension();
    std::uint32_t c[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a)
    {
        const double s = (x[a] - domain_.min()[a])/cellWidth_[a];
        std::int64_t ci = std::isfinite(s) ? std::int64_t(std::floor(s)) : 0;
        if (domain_.periodic(a))
        {
            ci %= nCells_[a];
            if (ci < 0) ci += nCells_[a];
        }
        ci = std::min<std::int64_t>(std::max<std::int64_t>(ci, 0), nCells_[a] - 1);
        c[a] = std::uint32_t(ci);
    }
    return hilbertIndex(c, dim, bits_);
}


std::vector<std::size_t> Foam::slurry::spatialOrder::order
(
    const vec3* x,
    const std::size_t n
) const
{
    struct keyed
    {
        std::uint64_t key;
        std::size_t index;
    };
    std::vector<keyed> k(n);

    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        k[i] = {key(x[i]), i};
    }

    // (key, index) is a total order: the result does not depend on the
    // sort's algorithm
    std::sort
    (
        k.begin(), k.end(),
        [](const keyed& a, const keyed& b)
        {
            return a.key < b.key || (a.key == b.key && a.index < b.index);
        }
    );

    std::vector<std::size_t> result(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        result[i] = k[i].index;
    }
    return result;
}


// ************************************************************************* //
