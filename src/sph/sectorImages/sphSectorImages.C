/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphSectorImages.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sphSectorImages::sphSectorImages
(
    const std::shared_ptr<const sectorPeriodicity>& sector
)
:
    sector_(sector),
    nFluid_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::sphSectorImages::choose
(
    const vec3* x,
    const std::size_t nF,
    const vec3* wx,
    const std::size_t nW,
    const scalar rc
)
{
    source_.clear();
    turn_.clear();
    nFluid_ = 0;
    if (sector_)
    {
        sector_->images(x, nF, rc, source_, turn_);
        nFluid_ = source_.size();
        sector_->images(wx, nW, rc, source_, turn_);
    }
}


void Foam::slurry::sphSectorImages::fluidImagePositions
(
    const vec3* x,
    vec3* images
) const
{
    for (std::size_t g = 0; g < nFluid_; ++g)
    {
        images[g] =
            sector_->origin()
          + sector_->turned(x[source_[g]] - sector_->origin(), turn_[g]);
    }
}


const Foam::scalar* Foam::slurry::sphSectorImages::withImages
(
    const scalar* f,
    const std::size_t nF,
    std::vector<scalar>& all
) const
{
    if (nFluid_ == 0)
    {
        return f;
    }
    all.resize(nF + nFluid_);
    std::copy(f, f + nF, all.begin());
    for (std::size_t g = 0; g < nFluid_; ++g)
    {
        all[nF + g] = f[source_[g]];
    }
    return all.data();
}


const Foam::slurry::vec3* Foam::slurry::sphSectorImages::withImages
(
    const vec3* v,
    const std::size_t nF,
    std::vector<vec3>& all
) const
{
    if (nFluid_ == 0)
    {
        return v;
    }
    all.resize(nF + nFluid_);
    std::copy(v, v + nF, all.begin());
    for (std::size_t g = 0; g < nFluid_; ++g)
    {
        all[nF + g] = sector_->turned(v[source_[g]], turn_[g]);
    }
    return all.data();
}


// ************************************************************************* //
