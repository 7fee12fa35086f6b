/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::pairContactList

Description
    The persistent list of particle pairs of a DEM set that may touch, with
    the contact history of each (tangential overlap, EPSD rolling torque).
    Free of OpenFOAM.

    A Verlet list: every pair (i, j), i < j, whose gap is below the skin,
    \f$ |x_i - x_j| < R_i + R_j + s \f$, found with a cell-linked list.  It
    stays valid until a particle has moved s/2 (the caller tests that) or
    the set was reordered (valid() tests that).  Pairs are ordered by i,
    and within a row by j; the pairs of particle p as the second partner
    are indexed too (secondBegin/secondEnd), so that a force sweep over the
    pairs stores one result per pair and a particle then gathers its own
    sum without scattered writes, in ascending partner order.  That order
    does not depend on when the list was built, and non-touching pairs add
    exact zeros, so the sums, and thus the run, do not depend on the
    rebuild times or the thread count (restarts are bit-identical).

    Storage is a particleSet (state()), one entry per pair: idI, idJ
    (particle ids, int64) and tangentialOverlap, rollingTorque (vec3) of
    i's side (j's is the opposite).  A rebuild carries the history of
    every pair that is still listed over by particle id, so neither a
    reordering of the particles nor a restart loses a contact.

    Rotational periodicity (enableTurns()): the positions of the search
    are those of the particles, x[0, n), then of their images, x[n ..),
    image g being particle source[g] turned by turn[g] sector angles
    about the axis (sectorImages).  A pair (i, image g) stands for
    the contact of i with the image of source[g]; the canonical form of
    a contact across a seam is the one whose turn t, taken in
    (-S/2, S/2] for S sectors, is positive (both views when t = S/2: the
    one whose first partner has the smaller id), so the caller passes
    the images of positive turns only and every contact is listed once.
    Its history (i's side, in i's frame) is kept by (idI, idJ, turn).
    When particles wrap into the sector (turned by w) turnHistories()
    re-keys the pairs and turns the first partner's histories with it,
    before the rebuild that carries them.

    Checkpoints hold checkpointState(): the pairs with a non-zero history
    only, in list order.  They are all that a rebuild carries; the other
    listed pairs depend on when the list was last built, which a restart
    changes (it builds at the restart time), so without them a restarted
    run writes the same checkpoints as an uninterrupted one, bit for bit.

SourceFiles
    pairContactList.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_pairContactList_H
#define slurry_granular_pairContactList_H

#include "particleSet.H"
#include "cellLinkedList.H"
#include "sectorImages.H"
#include "threadBlocks.H"

#include <Eigen/Dense>

namespace Foam
{
namespace slurry
{
namespace granular
{

//- The images appended to the positions of a pair list build (none:
//  size 0): image g is particle source[g] turned by turn[g] sector angles
struct pairImageSet
{
    const std::uint32_t* source = nullptr;
    const int* turn = nullptr;
    std::size_t size = 0;

    //- Number of sectors round the axis
    int sectors = 0;

    //- No images
    pairImageSet() = default;

    //- The images of a choice of positive turns
    explicit pairImageSet(const sectorImages& images)
    :
        source(images.sources()),
        turn(images.turnsOf()),
        size(images.nImages()),
        sectors(int(images.sector().sectors()))
    {}
};


/*---------------------------------------------------------------------------*\
                       Class pairContactList Declaration
\*---------------------------------------------------------------------------*/

class pairContactList
{
public:

    typedef pairImageSet imageSet;


private:

    // Private data

        //- Pairs and their histories, by particle id
        particleSet state_;

        //- The pairs of state_ with a history (checkpointState())
        particleSet saved_;

        //- Index pairs (valid while built)
        std::vector<std::uint32_t> first_;
        std::vector<std::uint32_t> second_;

        //- Pairs with first partner p: [rowStart_[p], rowStart_[p + 1])
        std::vector<std::size_t> rowStart_;

        //- Pairs with second partner p: secondPairs_[secondStart_[p] ..]
        std::vector<std::size_t> secondStart_;
        std::vector<std::uint32_t> secondPairs_;

        //- Ids at the last build
        std::vector<std::int64_t> ids_;

        //- Pairs carry a turn (rotational periodicity)
        bool turns_;

        bool built_;

        std::size_t nBuilds_;
        std::size_t nCarried_;


    // Private member functions

        //- A history of the state carried to the build: the current
        //  index of its partner, its index in the state, its turn and
        //  whether it is stored as the partner's side
        struct carried
        {
            std::uint32_t partner;
            std::uint32_t old;
            std::int32_t turn;
            bool flip;
        };

        //- The histories of the state by the current index of the
        //  partner with the smaller index (a pair across a seam: by its
        //  first partner, the pair as stored): rows[start[p] ..)
        void carriedRows
        (
            const std::int64_t* id,
            const std::size_t n,
            std::vector<std::size_t>& start,
            std::vector<carried>& rows
        ) const;

        //- The partners within the skin of each particle, each thread's
        //  rows (ascending in j) in its buffer, their counts per particle
        static void searchRows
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
        );

        //- The listed pairs of a build and their histories (the next
        //  state)
        struct builtRows
        {
            std::vector<std::int64_t> I, J, T;
            std::vector<vec3> S, M;
        };

        //- The pairs of the rows found (first_, second_, rowStart_
        //  sized) with the histories carried; their number returned
        std::size_t fillRows
        (
            const std::int64_t* id,
            const std::size_t n,
            const imageSet& images,
            const threadBlocks& blocks,
            const std::vector<std::vector<std::uint32_t>>& buffers,
            const std::vector<std::size_t>& oldStart,
            const std::vector<carried>& oldRows,
            builtRows& rows
        );

        //- Pairs by their second partner (particle or image), ascending
        //  in the first
        void indexSecondPartners(const std::size_t nAll);


public:

    // Constructors

        //- Empty list whose state set has the given name
        explicit pairContactList(const std::string& name);


    // Access

        particleSet& state() { return state_; }
        const particleSet& state() const { return state_; }

        std::size_t size() const { return first_.size(); }

        const std::uint32_t* first() const { return first_.data(); }
        const std::uint32_t* second() const { return second_.data(); }

        std::size_t rowBegin(std::size_t p) const { return rowStart_[p]; }
        std::size_t rowEnd(std::size_t p) const { return rowStart_[p + 1]; }

        std::size_t secondBegin(std::size_t p) const
        {
            return secondStart_[p];
        }
        std::size_t secondEnd(std::size_t p) const
        {
            return secondStart_[p + 1];
        }
        std::uint32_t secondPair(std::size_t k) const
        {
            return secondPairs_[k];
        }

        vec3* tangentialOverlap()
        {
            return state_.get<vec3>("tangentialOverlap").begin();
        }
        vec3* rollingTorque()
        {
            return state_.get<vec3>("rollingTorque").begin();
        }
        const vec3* tangentialOverlap() const
        {
            return state_.get<vec3>("tangentialOverlap").begin();
        }
        const vec3* rollingTorque() const
        {
            return state_.get<vec3>("rollingTorque").begin();
        }

        //- Whether the list is built for the particles with these ids in
        //  this order (false after the solver sorted the set, and before
        //  the first build)
        bool valid(const std::int64_t* id, std::size_t n) const;

        //- Number of builds so far, and of histories carried by the last
        std::size_t nBuilds() const { return nBuilds_; }
        std::size_t nCarried() const { return nCarried_; }

        //- Number of pairs with a non-zero history
        std::size_t nWithHistory() const;

        //- Whether the list has been built (the state follows it)
        bool built() const { return built_; }

        //- Whether the pairs carry a turn (rotational periodicity)
        bool turns() const { return turns_; }

        //- Turn of each pair's second partner (turns() only)
        const std::int64_t* turn() const
        {
            return state_.get<std::int64_t>("turn").begin();
        }

        //- The set a checkpoint saves or loads: before the first build
        //  the state itself (a checkpoint is read into it, the first build
        //  carries its histories), afterwards the pairs of the state with
        //  a non-zero history, copied in list order at this call
        particleSet& checkpointState();


    // Edit

        //- Pairs carry a turn: a state field 'turn' (int64) of checkpoints
        //  (before the first build)
        void enableTurns();

        //- Find the pairs within the skin with the cells (cut-off at
        //  least 2 max(R) + skin, built here on x) and carry the history of
        //  every listed pair of the state by particle id (and turn).  x
        //  and R hold n particles and then the images (of positive
        //  turns), id the particles' ids
        void build
        (
            cellLinkedList& cells,
            const vec3* x,
            const double* R,
            const std::int64_t* id,
            std::size_t n,
            double skin,
            const imageSet& images = imageSet()
        );

        //- Particles wrapped into the sector, particle p (ids id[0, n))
        //  turned by wrapped[p] sector angles: re-key every pair of the
        //  state to its canonical form and turn the first partner's
        //  histories with it.  turns[k + sectors - 1] is the turn by k
        //  sector angles, |k| < sectors
        void turnHistories
        (
            const std::int64_t* id,
            std::size_t n,
            const int* wrapped,
            int sectors,
            const std::vector<Eigen::Matrix3d>& turns
        );

        //- Forget the index pairs (the state is kept)
        void invalidate() { built_ = false; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- A turn as its smallest equivalent, in (-S/2, S/2] for S sectors
inline int canonicalTurn(int k, const int sectors)
{
    k %= sectors;
    if (2*k > sectors) k -= sectors;
    else if (2*k <= -sectors) k += sectors;
    return k;
}

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
