/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "rotationalImages.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::dem::rotationalImages::rotationalImages
(
    const sectorPeriodicity& sector
)
:
    sector_(sector),
    n_(0)
{
    const int S = int(sector_.sectors());
    for (int k = -(S - 1); k <= S - 1; ++k)
    {
        turns_.push_back(sector_.turn(k));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::slurry::dem::pairContactList::imageSet
Foam::slurry::dem::rotationalImages::imageSet() const
{
    pairContactList::imageSet s;
    s.source = source_.data();
    s.turn = turn_.data();
    s.size = source_.size();
    s.sectors = int(sector_.sectors());
    return s;
}


void Foam::slurry::dem::rotationalImages::choose
(
    const vec3* x,
    const double* R,
    const std::size_t n,
    const double cutoff
)
{
    std::vector<std::uint32_t> source;
    std::vector<int> turn;
    sector_.images(x, n, cutoff, source, turn);

    // Positive turns only (sources ascending, as the sector gives them)
    source_.clear();
    turn_.clear();
    start_.assign(n + 1, 0);
    for (std::size_t g = 0; g < source.size(); ++g)
    {
        if (turn[g] > 0)
        {
            source_.push_back(source[g]);
            turn_.push_back(turn[g]);
            ++start_[source[g] + 1];
        }
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        start_[p + 1] += start_[p];
    }

    n_ = n;
    const std::size_t nAll = n + source_.size();
    x_.resize(nAll);
    v_.resize(nAll);
    w_.resize(nAll);
    R_.assign(R, R + n);
    R_.resize(nAll);
    for (std::size_t g = 0; g < source_.size(); ++g)
    {
        R_[n + g] = R[source_[g]];
    }
}


void Foam::slurry::dem::rotationalImages::place
(
    const vec3* x,
    const vec3* v,
    const vec3* w
)
{
    const std::size_t n = n_;
    std::copy(x, x + n, x_.begin());
    std::copy(v, v + n, v_.begin());
    std::copy(w, w + n, w_.begin());
    const vec3& o = sector_.origin();
    for (std::size_t g = 0; g < source_.size(); ++g)
    {
        const std::uint32_t s = source_[g];
        const Eigen::Matrix3d& T = turn(turn_[g]);
        x_[n + g] = o + T*(x[s] - o);
        v_[n + g] = T*v[s];
        w_[n + g] = T*w[s];
    }
}


// ************************************************************************* //
