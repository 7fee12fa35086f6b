/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::wallContactList

Description
    The particle-wall contacts of a DEM set with their history, ordered by
    particle and, per particle, by (wall, feature).  Free of OpenFOAM.

    A contact is identified by the particle's id, the wall's index and the
    feature of the wall (0 for a plane or cylinder; a face, edge or vertex
    key of a triangulated wall, see triMesh).  The list is rebuilt every
    step from the contacts found (assign); the history of a contact is
    taken from the previous step's contact of the same particle, wall and
    feature, or, when the contact moved to a neighbouring feature of a
    triangulated wall (a sphere rolling from one facet over an edge to the
    next), from the previous contact of that particle and wall that has
    no successor and whose normal is closest (within 45 degrees; see
    inherit()).

    Storage is a particleSet (state()), saved in checkpoints as a state set
    of the model: particleId, wall, feature (int64) and normal,
    tangentialOverlap, rollingTorque (vec3).  After a restart or the
    solver's sorting, index() maps the ids back to the particle order.

SourceFiles
    wallContactList.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_wallContactList_H
#define slurry_granular_wallContactList_H

#include "particleSet.H"

#include <Eigen/Dense>

namespace Foam
{
namespace slurry
{
namespace granular
{

//- One particle-wall contact found in a force sweep
struct wallContactRecord
{
    std::uint32_t particle = 0;
    std::int32_t wall = 0;
    std::int64_t feature = 0;
    vec3 normal = vec3::UnitZ();            //!< from the wall to the centre
    vec3 point = vec3::Zero();              //!< contact point on the wall
    vec3 tangentialOverlap = vec3::Zero();
    vec3 rollingTorque = vec3::Zero();
    vec3 force = vec3::Zero();              //!< on the wall [N]
    vec3 torque = vec3::Zero();             //!< on the wall about its centre
    double overlap = 0;                     //!< [m]
};


/*---------------------------------------------------------------------------*\
                       Class wallContactList Declaration
\*---------------------------------------------------------------------------*/

class wallContactList
{
    // Private data

        particleSet state_;

        std::vector<std::uint32_t> particle_;
        std::vector<double> overlap_;

        //- Contacts of particle p: [start_[p], start_[p + 1])
        std::vector<std::size_t> start_;

        //- Whether particle_ and start_ follow the current particle order
        bool indexed_;

        //- The state's fields (refreshed whenever its size changes)
        const std::int64_t* wall_;
        const std::int64_t* feature_;
        const vec3* normal_;
        const vec3* tangentialOverlap_;
        const vec3* rollingTorque_;


    // Private member functions

        void cacheFields();


public:

    //- Cosine of the largest angle between the normals of a contact that
    //  moved to another feature and its predecessor
    static constexpr double inheritCosine = 0.7071067811865476;


    // Constructors

        explicit wallContactList(const std::string& name);


    // Access

        particleSet& state() { return state_; }
        const particleSet& state() const { return state_; }

        std::size_t size() const { return state_.size(); }
        bool indexed() const { return indexed_; }

        std::size_t begin(std::size_t p) const { return start_[p]; }
        std::size_t end(std::size_t p) const { return start_[p + 1]; }

        std::uint32_t particle(std::size_t k) const { return particle_[k]; }
        double overlap(std::size_t k) const { return overlap_[k]; }

        const std::int64_t* wall() const { return wall_; }
        const std::int64_t* feature() const { return feature_; }
        const vec3* normal() const { return normal_; }
        const vec3* tangentialOverlap() const { return tangentialOverlap_; }
        const vec3* rollingTorque() const { return rollingTorque_; }


    // Edit

        //- Index the contacts by the particles with ids id[0, n) (after a
        //  restart or a reordering); contacts of unknown particles or of
        //  walls >= nWalls are dropped
        void index(const std::int64_t* id, std::size_t n, std::size_t nWalls);

        //- Replace the contacts by the records of the buffers, which hold
        //  consecutive particle ranges in order
        void assign
        (
            const std::vector<std::vector<wallContactRecord>>& buffers,
            const std::int64_t* id,
            std::size_t n
        );

        //- Turn the stored contacts of particle p with it (a particle
        //  wrapped into a rotationally periodic sector, whose walls the
        //  turn maps onto themselves).  Requires indexed()
        void turn(std::size_t p, const Eigen::Matrix3d& R);

        //- Give each record of particle p, records[0, nRecords) ordered
        //  by (wall, feature), the history of its predecessor among the
        //  stored contacts of p: the same (wall, feature), else the
        //  unclaimed contact of the same wall with the closest normal
        //  (cosine > inheritCosine).  Requires indexed()
        void inherit
        (
            std::size_t p,
            wallContactRecord* records,
            std::size_t nRecords
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
