/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The walls of the DEM model: made from the 'walls' dictionary, their
    poses at a time, the candidate walls and triangles of every particle
    (built with the pair list), the bound of their displacement since the
    build and the loads of the particles on them.

\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "threadBlocks.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::makeWalls()
{
    if (!demDict_.found("walls", keyType::LITERAL))
    {
        return;
    }
    const dictionary& wd = input::subDict(demDict_, "walls");
    for (const entry& e : wd)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wd)
                << "Entry '" << e.keyword() << "' in " << wd.name()
                << " must be a wall sub-dictionary" << nl
                << exit(FatalIOError);
        }
        walls_.emplace_back
        (
            new granular::demWall
            (
                e.keyword(), e.dict(), context_.domain, table_,
                context_.runTime
            )
        );
    }
}

void Foam::slurry::particleModels::dem::measureWalls()
{
    const domainBox& box = context_.domain;
    lever_.assign(walls_.size(), 0);
    for (label wi = 0; wi < label(walls_.size()); ++wi)
    {
        const granular::demWall& W = *walls_[wi];
        const vec3 o = W.motion().origin();
        double lever = 0;
        for (int c = 0; c < 8; ++c)
        {
            vec3 corner;
            for (int a = 0; a < 3; ++a)
            {
                corner[a] = (c >> a) & 1 ? box.max()[a] : box.min()[a];
            }
            lever = max(lever, (corner - o).norm());
        }
        lever_[wi] = lever;
        if (W.isSurface())
        {
            walls_[wi]->mesh().buildGrid(Rmax_ + skin_);
        }
    }
}


bool Foam::slurry::particleModels::dem::wallsNeedRebuild
(
    const double dMax
) const
{
    bool rebuildNow = false;
    for (label wi = 0; wi < label(walls_.size()); ++wi)
    {
        double dWall = 0;
        if (walls_[wi]->moving())
        {
            dWall = walls_[wi]->displacement
            (
                pose_[wi], poseBuild_[wi], lever_[wi]
            );
        }
        rebuildNow = rebuildNow || (dMax + dWall > contactSkin());
    }
    return rebuildNow;
}


void Foam::slurry::particleModels::dem::sumWallLoads(const scalar dt)
{
    // Loads on the walls and the deepest wall contact (serial: the same
    // sums for any thread count)
    const double* R = set_.get<double>("radius").begin();
    maxWallOverlap_ = 0;
    maxWallRatio_ = 0;
    for (const auto& buf : wallBuffers_)
    {
        for (const granular::wallContactRecord& r : buf)
        {
            maxWallOverlap_ = max(maxWallOverlap_, r.overlap);
            maxWallRatio_ = max(maxWallRatio_, r.overlap/R[r.particle]);
            if (dt > 0)
            {
                wallLoad& l = loadSum_[r.wall];
                l.force += r.force;
                l.torque += r.torque;
                l.nContacts += 1;
                wallLoad& ls = stepLoad_[r.wall];
                ls.force += r.force;
                ls.torque += r.torque;
                ls.nContacts += 1;
            }
        }
    }
    if (dt > 0)
    {
        ++loadSamples_;
        ++stepSamples_;
    }
}

void Foam::slurry::particleModels::dem::placeWalls(const scalar t)
{
    for (label w = 0; w < label(walls_.size()); ++w)
    {
        if (walls_[w]->moving())
        {
            pose_[w] = walls_[w]->motion().at(t);
        }
    }
}

void Foam::slurry::particleModels::dem::buildWallCandidates()
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* R = set_.get<double>("radius").begin();

    candStart_.assign(n + 1, 0);
    cands_.clear();
    if (walls_.empty())
    {
        return;
    }

    const threadBlocks blocks(n, threadBlocks::threadsFor(n, neighbourThreshold));
    const int nThreads = blocks.nThreads();
    std::vector<std::vector<wallCandidate>> buffers(nThreads);

    #pragma omp parallel num_threads(nThreads)
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);
        std::vector<wallCandidate>& buf = buffers[t];
        std::vector<std::int32_t> tris;

        for (std::size_t i = lo; i < hi; ++i)
        {
            const std::size_t before = buf.size();
            const double reach = R[i] + skin_;
            for (label w = 0; w < label(walls_.size()); ++w)
            {
                const granular::demWall& W = *walls_[w];
                const vec3 x0 = toReference(w, x[i]);
                if (!W.isSurface())
                {
                    if (W.distance(x0) < reach)
                    {
                        buf.push_back({std::int32_t(w), -1});
                    }
                }
                else
                {
                    tris.clear();
                    W.mesh().near(x0, reach, tris);
                    for (const std::int32_t f : tris)
                    {
                        buf.push_back({std::int32_t(w), f});
                    }
                }
            }
            candStart_[i + 1] = buf.size() - before;
        }
    }

    for (std::size_t i = 0; i < n; ++i)
    {
        candStart_[i + 1] += candStart_[i];
    }
    cands_.reserve(candStart_[n]);
    for (const auto& b : buffers)
    {
        cands_.insert(cands_.end(), b.begin(), b.end());
    }
}


// ************************************************************************* //
