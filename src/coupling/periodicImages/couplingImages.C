/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "couplingImages.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::couplingImages::couplingImages(const sectorPeriodicity* sector)
:
    sector_(sector),
    n_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::couplingImages::choose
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
    const std::size_t nAll = size();
    x_.resize(nAll);
    index_.resize(nAll);
    std::copy(x, x + n, x_.begin());
    for (std::size_t i = 0; i < n; ++i)
    {
        index_[i] = std::uint32_t(i);
    }
    for (std::size_t g = 0; g < source_.size(); ++g)
    {
        const std::uint32_t s = source_[g];
        x_[n + g] =
            sector_->origin() + sector_->turned(x[s] - sector_->origin(), turn_[g]);
        index_[n + g] = s;
    }
}


void Foam::slurry::couplingImages::turnedCopy
(
    const vec3* v,
    std::vector<vec3>& all
) const
{
    all.resize(size());
    std::copy(v, v + n_, all.begin());
    for (std::size_t g = 0; g < source_.size(); ++g)
    {
        all[n_ + g] = sector_->turned(v[source_[g]], turn_[g]);
    }
}


void Foam::slurry::couplingImages::copy
(
    const double* s,
    std::vector<double>& all
) const
{
    all.resize(size());
    for (std::size_t k = 0; k < all.size(); ++k)
    {
        all[k] = s[index_[k]];
    }
}


// ************************************************************************* //
