/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sectorImages.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sectorImages::sectorImages
(
    const sectorPeriodicity* sector,
    const turnSelection selection
)
:
    sector_(sector),
    selection_(selection),
    n_(0),
    start_(1, 0)
{
    if (sector_)
    {
        const int S = int(sector_->sectors());
        for (int k = -(S - 1); k <= S - 1; ++k)
        {
            turns_.push_back(sector_->turn(k));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::sectorImages::choose
(
    const vec3* x,
    const std::size_t n,
    const double cutoff
)
{
    n_ = n;
    source_.clear();
    turn_.clear();
    if (sector_)
    {
        sector_->images(x, n, cutoff, source_, turn_);
    }
    if (selection_ == turnSelection::positive)
    {
        // (sources stay ascending)
        std::size_t kept = 0;
        for (std::size_t g = 0; g < source_.size(); ++g)
        {
            if (turn_[g] > 0)
            {
                source_[kept] = source_[g];
                turn_[kept] = turn_[g];
                ++kept;
            }
        }
        source_.resize(kept);
        turn_.resize(kept);
    }

    start_.assign(n + 1, 0);
    for (const std::uint32_t s : source_)
    {
        ++start_[s + 1];
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        start_[p + 1] += start_[p];
    }

    index_.resize(size());
    for (std::size_t i = 0; i < n; ++i)
    {
        index_[i] = std::uint32_t(i);
    }
    std::copy(source_.begin(), source_.end(), index_.begin() + n);

    place(x);
}


void Foam::slurry::sectorImages::place(const vec3* x)
{
    x_.resize(size());
    std::copy(x, x + n_, x_.begin());
    placeImages(x_.data());
}


void Foam::slurry::sectorImages::placeImages(vec3* all) const
{
    if (source_.empty())
    {
        return;
    }
    const vec3& o = sector_->origin();
    for (std::size_t g = 0; g < source_.size(); ++g)
    {
        all[n_ + g] = o + sector_->turned(all[source_[g]] - o, turn_[g]);
    }
}


void Foam::slurry::sectorImages::turnedCopy
(
    const vec3* v,
    std::vector<vec3>& all
) const
{
    all.resize(size());
    std::copy(v, v + n_, all.begin());
    turnImages(all.data());
}


void Foam::slurry::sectorImages::turnImages(vec3* all) const
{
    for (std::size_t g = 0; g < source_.size(); ++g)
    {
        all[n_ + g] = sector_->turned(all[source_[g]], turn_[g]);
    }
}


// ************************************************************************* //
