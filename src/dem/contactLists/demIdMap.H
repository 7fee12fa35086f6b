/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::idMap

Description
    Particle id to current index: a dense table when the ids are small
    non-negative numbers (the usual 0 .. N-1 of fillParticles), a hash map
    otherwise.  Contact histories are stored by particle id so that they
    survive the solver's sorting and restarts; this map turns them back
    into indices.  Free of OpenFOAM.

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_demIdMap_H
#define slurry_granular_demIdMap_H

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace granular
{

class idMap
{
    std::vector<std::int64_t> dense_;
    std::unordered_map<std::int64_t, std::int64_t> sparse_;
    bool isDense_ = true;

public:

    //- Map the ids id[0, n) to their indices
    void build(const std::int64_t* id, const std::size_t n)
    {
        std::int64_t lo = 0, hi = -1;
        if (n)
        {
            lo = *std::min_element(id, id + n);
            hi = *std::max_element(id, id + n);
        }
        isDense_ = (lo >= 0 && hi < std::int64_t(4*n + 1024));
        sparse_.clear();
        dense_.clear();
        if (isDense_)
        {
            dense_.assign(std::size_t(hi + 1), -1);
            for (std::size_t i = 0; i < n; ++i)
            {
                dense_[id[i]] = std::int64_t(i);
            }
        }
        else
        {
            sparse_.reserve(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                sparse_[id[i]] = std::int64_t(i);
            }
        }
    }

    //- Index of an id, -1 if absent
    std::int64_t operator()(const std::int64_t i) const
    {
        if (isDense_)
        {
            return (i >= 0 && i < std::int64_t(dense_.size())) ? dense_[i] : -1;
        }
        const auto it = sparse_.find(i);
        return it == sparse_.end() ? -1 : it->second;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
