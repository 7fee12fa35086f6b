/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallContactList.H"
#include "demIdMap.H"

#include <algorithm>
#include <numeric>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::wallContactList::wallContactList(const std::string& name)
:
    state_(name),
    indexed_(false),
    wall_(nullptr),
    feature_(nullptr),
    normal_(nullptr),
    tangentialOverlap_(nullptr),
    rollingTorque_(nullptr)
{
    for (const auto& f : state_.fields())
    {
        f->setFlags(noFlags);
    }
    state_.add<std::int64_t>("particleId", restart, -1);
    state_.add<std::int64_t>("wall", restart, -1);
    state_.add<std::int64_t>("feature", restart, 0);
    state_.add<vec3>("normal", restart, vec3::UnitZ());
    state_.add<vec3>("tangentialOverlap", restart, vec3::Zero());
    state_.add<vec3>("rollingTorque", restart, vec3::Zero());
    cacheFields();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::wallContactList::cacheFields()
{
    wall_ = state_.get<std::int64_t>("wall").begin();
    feature_ = state_.get<std::int64_t>("feature").begin();
    normal_ = state_.get<vec3>("normal").begin();
    tangentialOverlap_ = state_.get<vec3>("tangentialOverlap").begin();
    rollingTorque_ = state_.get<vec3>("rollingTorque").begin();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::granular::wallContactList::index
(
    const std::int64_t* id,
    const std::size_t n,
    const std::size_t nWalls
)
{
    idMap map;
    map.build(id, n);

    const std::size_t nc = state_.size();
    cacheFields();
    const std::int64_t* pid = state_.get<std::int64_t>("particleId").begin();
    const std::int64_t* w = wall();
    const std::int64_t* f = feature();

    std::vector<std::int64_t> p(nc);
    std::vector<std::size_t> order;
    order.reserve(nc);
    for (std::size_t k = 0; k < nc; ++k)
    {
        p[k] = map(pid[k]);
        if (p[k] >= 0 && w[k] >= 0 && std::size_t(w[k]) < nWalls)
        {
            order.push_back(k);
        }
    }
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](std::size_t a, std::size_t b)
        {
            if (p[a] != p[b]) return p[a] < p[b];
            if (w[a] != w[b]) return w[a] < w[b];
            return f[a] < f[b];
        }
    );

    particle_.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        particle_[k] = std::uint32_t(p[order[k]]);
    }
    state_.permute(order);
    cacheFields();
    overlap_.assign(order.size(), 0);

    start_.assign(n + 1, 0);
    for (const std::uint32_t q : particle_)
    {
        ++start_[q + 1];
    }
    for (std::size_t q = 0; q < n; ++q)
    {
        start_[q + 1] += start_[q];
    }
    indexed_ = true;
}


void Foam::slurry::granular::wallContactList::assign
(
    const std::vector<std::vector<wallContactRecord>>& buffers,
    const std::int64_t* id,
    const std::size_t n
)
{
    std::size_t nc = 0;
    for (const auto& b : buffers)
    {
        nc += b.size();
    }
    state_.resize(nc);
    particle_.resize(nc);
    overlap_.resize(nc);

    std::int64_t* pid = state_.get<std::int64_t>("particleId").begin();
    std::int64_t* w = state_.get<std::int64_t>("wall").begin();
    std::int64_t* f = state_.get<std::int64_t>("feature").begin();
    vec3* nrm = state_.get<vec3>("normal").begin();
    vec3* S = state_.get<vec3>("tangentialOverlap").begin();
    vec3* M = state_.get<vec3>("rollingTorque").begin();
    cacheFields();

    std::size_t k = 0;
    for (const auto& b : buffers)
    {
        for (const wallContactRecord& r : b)
        {
            particle_[k] = r.particle;
            overlap_[k] = r.overlap;
            pid[k] = id[r.particle];
            w[k] = r.wall;
            f[k] = r.feature;
            nrm[k] = r.normal;
            S[k] = r.tangentialOverlap;
            M[k] = r.rollingTorque;
            ++k;
        }
    }

    start_.assign(n + 1, 0);
    for (const std::uint32_t q : particle_)
    {
        ++start_[q + 1];
    }
    for (std::size_t q = 0; q < n; ++q)
    {
        start_[q + 1] += start_[q];
    }
    indexed_ = true;
}


void Foam::slurry::granular::wallContactList::inherit
(
    const std::size_t p,
    wallContactRecord* records,
    const std::size_t nRecords
) const
{
    const std::size_t b = start_[p];
    const std::size_t e = start_[p + 1];
    if (b == e)
    {
        return;
    }
    const std::int64_t* w = wall();
    const std::int64_t* f = feature();
    const vec3* nrm = normal();
    const vec3* S = tangentialOverlap();
    const vec3* M = rollingTorque();

    // Few contacts per particle: claims in a small bit set
    constexpr std::size_t maxOld = 64;
    bool claimed[maxOld] = {false};
    const std::size_t nOld = std::min(e - b, maxOld);
    bool unmatched = false;

    // Same wall and feature
    for (std::size_t r = 0; r < nRecords; ++r)
    {
        wallContactRecord& rec = records[r];
        bool found = false;
        for (std::size_t o = 0; o < nOld; ++o)
        {
            const std::size_t k = b + o;
            if (!claimed[o] && w[k] == rec.wall && f[k] == rec.feature)
            {
                rec.tangentialOverlap = S[k];
                rec.rollingTorque = M[k];
                claimed[o] = true;
                found = true;
                break;
            }
        }
        if (!found)
        {
            rec.particle = UINT32_MAX;      // marks the record as unmatched
            unmatched = true;
        }
    }
    if (!unmatched)
    {
        return;
    }

    // A contact that moved to another feature of the same wall
    for (std::size_t r = 0; r < nRecords; ++r)
    {
        wallContactRecord& rec = records[r];
        if (rec.particle != UINT32_MAX)
        {
            continue;
        }
        rec.particle = std::uint32_t(p);
        double best = inheritCosine;
        std::size_t bestO = maxOld;
        for (std::size_t o = 0; o < nOld; ++o)
        {
            const std::size_t k = b + o;
            if (claimed[o] || w[k] != rec.wall)
            {
                continue;
            }
            const double c = nrm[k].dot(rec.normal);
            if (c > best)
            {
                best = c;
                bestO = o;
            }
        }
        if (bestO < maxOld)
        {
            const std::size_t k = b + bestO;
            rec.tangentialOverlap = S[k];
            rec.rollingTorque = M[k];
            claimed[bestO] = true;
        }
    }
}


void Foam::slurry::granular::wallContactList::turn
(
    const std::size_t p,
    const Eigen::Matrix3d& R
)
{
    vec3* n = state_.get<vec3>("normal").begin();
    vec3* S = state_.get<vec3>("tangentialOverlap").begin();
    vec3* M = state_.get<vec3>("rollingTorque").begin();
    for (std::size_t k = start_[p]; k < start_[p + 1]; ++k)
    {
        n[k] = R*n[k];
        S[k] = R*S[k];
        M[k] = R*M[k];
    }
}


// ************************************************************************* //
