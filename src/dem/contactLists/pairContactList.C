/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pairContactList.H"
#include "demIdMap.H"
#include "threadBlocks.H"

#include <algorithm>
#include <cstring>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Whether a pair has a history (as isZero(0): -0 counts as 0, NaN not)
inline bool hasHistory
(
    const Foam::slurry::vec3& S,
    const Foam::slurry::vec3& M
)
{
    return
        S[0] != 0 || S[1] != 0 || S[2] != 0
     || M[0] != 0 || M[1] != 0 || M[2] != 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::pairContactList::pairContactList(const std::string& name)
:
    state_(name),
    saved_(name),
    turns_(false),
    built_(false),
    nBuilds_(0),
    nCarried_(0)
{
    // The standard fields of a set are not used by a contact list
    for (const auto& f : state_.fields())
    {
        f->setFlags(noFlags);
    }
    state_.add<std::int64_t>("idI", restart, -1);
    state_.add<std::int64_t>("idJ", restart, -1);
    state_.add<vec3>("tangentialOverlap", restart, vec3::Zero());
    state_.add<vec3>("rollingTorque", restart, vec3::Zero());
    saved_ = state_;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::granular::pairContactList::enableTurns()
{
    if (!turns_)
    {
        turns_ = true;
        state_.add<std::int64_t>("turn", restart, 0);
        saved_.add<std::int64_t>("turn", restart, 0);
    }
}


bool Foam::slurry::granular::pairContactList::valid
(
    const std::int64_t* id,
    const std::size_t n
) const
{
    return
        built_
     && ids_.size() == n
     && (n == 0 || std::memcmp(ids_.data(), id, n*sizeof(std::int64_t)) == 0);
}


std::size_t Foam::slurry::granular::pairContactList::nWithHistory() const
{
    const vec3* S = tangentialOverlap();
    const vec3* M = rollingTorque();
    std::size_t count = 0;
    for (std::size_t k = 0; k < state_.size(); ++k)
    {
        count += (!S[k].isZero(0) || !M[k].isZero(0));
    }
    return count;
}


Foam::slurry::particleSet&
Foam::slurry::granular::pairContactList::checkpointState()
{
    if (!built_)
    {
        return state_;
    }

    const std::size_t np = state_.size();
    const std::int64_t* I = state_.get<std::int64_t>("idI").begin();
    const std::int64_t* J = state_.get<std::int64_t>("idJ").begin();
    const vec3* S = tangentialOverlap();
    const vec3* M = rollingTorque();
    const std::int64_t* T = turns_ ? turn() : nullptr;

    // One pass, appending (the backup of the solver asks every step)
    std::vector<std::int64_t>& sI = saved_.get<std::int64_t>("idI").values();
    std::vector<std::int64_t>& sJ = saved_.get<std::int64_t>("idJ").values();
    std::vector<vec3>& sS = saved_.get<vec3>("tangentialOverlap").values();
    std::vector<vec3>& sM = saved_.get<vec3>("rollingTorque").values();
    std::vector<std::int64_t>* sT =
        turns_ ? &saved_.get<std::int64_t>("turn").values() : nullptr;
    sI.clear();
    sJ.clear();
    sS.clear();
    sM.clear();
    if (sT)
    {
        sT->clear();
    }
    for (std::size_t k = 0; k < np; ++k)
    {
        if (hasHistory(S[k], M[k]))
        {
            sI.push_back(I[k]);
            sJ.push_back(J[k]);
            sS.push_back(S[k]);
            sM.push_back(M[k]);
            if (sT)
            {
                sT->push_back(T[k]);
            }
        }
    }
    saved_.resize(sI.size());
    return saved_;
}


void Foam::slurry::granular::pairContactList::carriedRows
(
    const std::int64_t* id,
    const std::size_t n,
    std::vector<std::size_t>& oldStart,
    std::vector<carried>& oldRows
) const
{
    idMap map;
    map.build(id, n);

    const std::size_t nOld = state_.size();
    const std::int64_t* oI = state_.get<std::int64_t>("idI").begin();
    const std::int64_t* oJ = state_.get<std::int64_t>("idJ").begin();
    const std::int64_t* oT = turns_ ? turn() : nullptr;
    const vec3* oS = tangentialOverlap();
    const vec3* oM = rollingTorque();

    oldStart.assign(n + 1, 0);
    std::vector<std::int64_t> oldLo(nOld, -1);
    for (std::size_t k = 0; k < nOld; ++k)
    {
        if (oS[k].isZero(0) && oM[k].isZero(0))
        {
            continue;
        }
        const std::int64_t a = map(oI[k]);
        const std::int64_t b = map(oJ[k]);
        const bool acrossSeam = oT && oT[k] != 0;
        if (a < 0 || b < 0 || (a == b && !acrossSeam))
        {
            continue;
        }
        oldLo[k] = acrossSeam ? a : std::min(a, b);
        ++oldStart[oldLo[k] + 1];
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        oldStart[p + 1] += oldStart[p];
    }
    oldRows.resize(oldStart[n]);
    std::vector<std::size_t> fill(oldStart.begin(), oldStart.end() - 1);
    for (std::size_t k = 0; k < nOld; ++k)
    {
        if (oldLo[k] < 0)
        {
            continue;
        }
        const std::int64_t a = map(oI[k]);
        const std::int64_t b = map(oJ[k]);
        const std::int32_t t = oT ? std::int32_t(oT[k]) : 0;
        oldRows[fill[oldLo[k]]++] =
            t != 0
          ? carried{std::uint32_t(b), std::uint32_t(k), t, false}
          : carried{std::uint32_t(std::max(a, b)), std::uint32_t(k), 0, a > b};
    }
}


void Foam::slurry::granular::pairContactList::searchRows
(
    cellLinkedList& cells,
    const vec3* x,
    const double* R,
    const std::int64_t* id,
    const std::size_t n,
    const double skin,
    const imageSet& images,
    const threadBlocks& blocks,
    std::vector<std::vector<std::uint32_t>>& buffers,
    std::vector<std::size_t>& counts
)
{
    const std::uint32_t* src = images.source;
    const int* iturn = images.turn;
    const int S = images.sectors;

    #pragma omp parallel num_threads(blocks.nThreads())
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);
        std::vector<std::uint32_t>& buf = buffers[t];
        buf.clear();
        buf.reserve((hi - lo)*8);

        for (std::size_t i = lo; i < hi; ++i)
        {
            const std::size_t before = buf.size();
            const double Ri = R[i] + skin;
            cells.forNeighbours
            (
                i, x,
                [&](std::size_t j, const vec3&, double r2)
                {
                    if (j > i)
                    {
                        if (j >= n)
                        {
                            const std::size_t g = j - n;
                            if
                            (
                                iturn[g] <= 0
                             || (
                                    2*iturn[g] == S && src[g] != i
                                 && id[src[g]] < id[i]
                                )
                            )
                            {
                                return;
                            }
                        }
                        const double c = Ri + R[j];
                        if (r2 < c*c)
                        {
                            buf.push_back(std::uint32_t(j));
                        }
                    }
                }
            );
            std::sort(buf.begin() + before, buf.end());
            counts[i] = buf.size() - before;
        }
    }
}


void Foam::slurry::granular::pairContactList::indexSecondPartners
(
    const std::size_t nAll
)
{
    const std::size_t np = second_.size();
    secondStart_.assign(nAll + 1, 0);
    for (std::size_t k = 0; k < np; ++k)
    {
        ++secondStart_[second_[k] + 1];
    }
    for (std::size_t p = 0; p < nAll; ++p)
    {
        secondStart_[p + 1] += secondStart_[p];
    }
    secondPairs_.resize(np);
    std::vector<std::size_t> fill(secondStart_.begin(), secondStart_.end() - 1);
    for (std::size_t k = 0; k < np; ++k)
    {
        secondPairs_[fill[second_[k]]++] = std::uint32_t(k);
    }
}


std::size_t Foam::slurry::granular::pairContactList::fillRows
(
    const std::int64_t* id,
    const std::size_t n,
    const imageSet& images,
    const threadBlocks& blocks,
    const std::vector<std::vector<std::uint32_t>>& buffers,
    const std::vector<std::size_t>& oldStart,
    const std::vector<carried>& oldRows,
    builtRows& rows
)
{
    const std::size_t np = first_.size();
    const vec3* oS = tangentialOverlap();
    const vec3* oM = rollingTorque();
    rows.I.resize(np);
    rows.J.resize(np);
    rows.T.resize(turns_ ? np : 0);
    rows.S.assign(np, vec3::Zero());
    rows.M.assign(np, vec3::Zero());
    std::int64_t* newI = rows.I.data();
    std::int64_t* newJ = rows.J.data();
    std::int64_t* newT = rows.T.data();
    vec3* newS = rows.S.data();
    vec3* newM = rows.M.data();
    std::size_t nCarried = 0;
    const std::uint32_t* src = images.source;
    const int* iturn = images.turn;

    #pragma omp parallel num_threads(blocks.nThreads()) reduction(+:nCarried)
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);
        const std::vector<std::uint32_t>& buf = buffers[t];
        std::size_t b = 0;
        for (std::size_t i = lo; i < hi; ++i)
        {
            for (std::size_t k = rowStart_[i]; k < rowStart_[i + 1]; ++k)
            {
                const std::uint32_t j = buf[b++];
                const bool image = (j >= n);
                const std::uint32_t partner = image ? src[j - n] : j;
                const std::int32_t pt = image ? iturn[j - n] : 0;
                first_[k] = std::uint32_t(i);
                second_[k] = j;
                newI[k] = id[i];
                newJ[k] = id[partner];
                if (turns_)
                {
                    newT[k] = pt;
                }

                // 3. Carry the history (i's side; flipped if stored as j's)
                for (std::size_t c = oldStart[i]; c < oldStart[i + 1]; ++c)
                {
                    if (oldRows[c].partner == partner && oldRows[c].turn == pt)
                    {
                        const std::uint32_t o = oldRows[c].old;
                        newS[k] = oldRows[c].flip ? vec3(-oS[o]) : oS[o];
                        newM[k] = oldRows[c].flip ? vec3(-oM[o]) : oM[o];
                        ++nCarried;
                        break;
                    }
                }
            }
        }
    }
    return nCarried;
}


void Foam::slurry::granular::pairContactList::build
(
    cellLinkedList& cells,
    const vec3* x,
    const double* R,
    const std::int64_t* id,
    const std::size_t n,
    const double skin,
    const imageSet& images
)
{
    const std::size_t nImages = images.size;
    const std::size_t nAll = n + nImages;
    if (nAll > std::size_t(UINT32_MAX))
    {
        throw std::length_error("pairContactList: more than 2^32 particles");
    }
    if (nImages && !turns_)
    {
        throw std::logic_error("pairContactList: images without turns");
    }

    // 1. The histories of the state
    std::vector<std::size_t> oldStart;
    std::vector<carried> oldRows;
    carriedRows(id, n, oldStart, oldRows);

    // 2. The pairs within the skin, rows ascending in j (the images
    //    after the particles); of a contact across half the turns (two
    //    equal views) the one whose first partner has the smaller id
    cells.build(x, nAll);
    const threadBlocks blocks(n, threadBlocks::threadsFor(n, neighbourThreshold));
    const int nThreads = blocks.nThreads();
    std::vector<std::vector<std::uint32_t>> buffers(nThreads);
    std::vector<std::size_t> counts(n);
    searchRows(cells, x, R, id, n, skin, images, blocks, buffers, counts);

    rowStart_.resize(n + 1);
    rowStart_[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        rowStart_[i + 1] = rowStart_[i] + counts[i];
    }
    const std::size_t np = rowStart_[n];

    first_.resize(np);
    second_.resize(np);
    builtRows rows;
    nCarried_ =
        fillRows(id, n, images, blocks, buffers, oldStart, oldRows, rows);

    state_.resize(np);
    state_.get<std::int64_t>("idI").values().swap(rows.I);
    state_.get<std::int64_t>("idJ").values().swap(rows.J);
    if (turns_)
    {
        state_.get<std::int64_t>("turn").values().swap(rows.T);
    }
    state_.get<vec3>("tangentialOverlap").values().swap(rows.S);
    state_.get<vec3>("rollingTorque").values().swap(rows.M);

    // 4. Pairs by their second partner
    indexSecondPartners(nAll);

    ids_.assign(id, id + n);
    built_ = true;
    ++nBuilds_;
}


void Foam::slurry::granular::pairContactList::turnHistories
(
    const std::int64_t* id,
    const std::size_t n,
    const int* wrapped,
    const int sectors,
    const std::vector<Eigen::Matrix3d>& turns
)
{
    if (!turns_)
    {
        throw std::logic_error("pairContactList: turnHistories without turns");
    }
    idMap map;
    map.build(id, n);
    const auto R = [&](const int k) -> const Eigen::Matrix3d&
    {
        return turns[std::size_t(k + sectors - 1)];
    };

    const std::size_t np = state_.size();
    std::int64_t* I = state_.get<std::int64_t>("idI").begin();
    std::int64_t* J = state_.get<std::int64_t>("idJ").begin();
    std::int64_t* T = state_.get<std::int64_t>("turn").begin();
    vec3* S = tangentialOverlap();
    vec3* M = rollingTorque();
    for (std::size_t k = 0; k < np; ++k)
    {
        const std::int64_t a = map(I[k]);
        const std::int64_t b = map(J[k]);
        if (a < 0 || b < 0)
        {
            continue;
        }
        const int wa = wrapped[a], wb = wrapped[b];
        if (wa == 0 && wb == 0)
        {
            continue;
        }

        // i turned by wa, j by wb: j's image that i touches is now j's
        // turn t + wa - wb, and i's side turned by wa
        const int t = canonicalTurn(int(T[k]) + wa - wb, sectors);
        vec3 s = wa ? vec3(R(wa)*S[k]) : S[k];
        vec3 m = wa ? vec3(R(wa)*M[k]) : M[k];
        if (t < 0 || (2*t == sectors && I[k] > J[k]))
        {
            // The other view: j with i's image, j's side in j's frame
            const int back = canonicalTurn(-t, sectors);
            std::swap(I[k], J[k]);
            T[k] = back;
            S[k] = -(R(-t)*s);
            M[k] = -(R(-t)*m);
        }
        else
        {
            T[k] = t;
            S[k] = s;
            M[k] = m;
        }
    }
}


// ************************************************************************* //
