/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleModels::dem

Description
    Discrete-element spheres (paper section 2.1, eqs 1-13), selected as
    'model dem;' for a particle set in constant/sphDemProperties; the
    physics is read from constant/demProperties.

    Contacts: the composed contact law of contactLaw.H (Hertz normal,
    viscoelastic damping from the restitution, Mindlin tangential with
    history and Coulomb limit, EPSD or constant-torque rolling resistance,
    each part chosen by keyword; materialTable.H) between every touching
    pair of spheres and between spheres and the walls (demWall.H: planes,
    inner and outer cylinders, triangulated STL/OBJ surfaces), with the
    interaction properties of the two materials.  Walls may rotate and
    translate with time-varying speeds (wallMotion).

    Contact search: a Verlet list of the pairs closer than the sum of
    their radii plus a skin (pairContactList), built with the cell-linked
    list and rebuilt when a particle has moved half the skin (or a wall
    has moved the skin minus the largest particle displacement near it),
    with a list of candidate walls and triangles per particle built at the
    same time.  Each step every listed pair that may touch (its gap at the
    build exceeds twice the largest displacement since: surely apart, and
    skipped) is evaluated once, a SIMD pack of touching pairs at a time
    (contactKernelBatch.H: two with SSE2, four with AVX); on one thread the force is added to both partners
    at once, on several it is stored per pair and every particle gathers
    its own sum (no scattered writes, no atomics).  Either way a particle
    adds the same numbers in the same order (ascending partner), which
    depends neither on the rebuild times nor on the thread count: runs are
    bit-identical for any number of threads, and restarts bit-identical.
    Contact histories are kept by particle id
    (and by wall and feature), carried over rebuilds, reorderings and
    restarts, and saved in checkpoints as the state sets <set>.demContacts
    (the pairs with a history) and <set>.demWallContacts.

    Memory order: by default the solver sorts the set by cell every
    sortInterval steps (cutoff()).  With reorderInterval N > 0 the model
    orders it itself instead: every N DEM steps (counted from the run's
    first step and kept in checkpoints), at the start of the step, it
    permutes the set into the row-major order of the search cells
    (reorderOrder cell) or along a Hilbert curve through them (hilbert,
    spatialOrder.H), skipping a permutation that changes nothing (a bed
    at rest), and rebuilds the lists.  The step indices are fixed and the
    order depends only on the positions and the previous order, so runs
    stay independent of the thread count and restarts bit-identical.  (A
    fixed interval, not the displacement-triggered rebuilds: those depend
    on when the lists were last built, which a restart changes, and a
    settled bed has none.)  A reordering changes which partner is the
    first of a pair and so the order of the force sums: a reordered run
    equals one without reordering up to round-off
    (tests/regression/demRestart).  A set coupled to a fluid
    (sphDemCoupling's fields on it) is not reordered by the model, as the
    coupling keeps particle indices from before the DEM step to after it.

    Which order is fastest (tests/benchmarks/dem, 1 thread, settled bed):
    not the most local one.  At 45 000 spheres the pair sweep ran about
    4 % slower in Hilbert order than in row-major cell order, and about
    10 % faster in the bed's initial order, sorted by height; at 200 000,
    Hilbert was 25 % slower than row-major and sorting by height no
    better.  Partners in row-major order lie in a few bands a cell row
    and a cell plane ahead that advance with the particle, which the
    hardware prefetchers can follow, while the Hilbert curve's jumps are
    irregular (the likely reason: the virtual machine of the measurements
    has no hardware counters to confirm it).  Hence the default: no
    reordering by the model.

    Integration: velocity Verlet (kick-drift-kick) of translation and
    rotation with gravity (rigidBodies.H); the damping and history
    increments use the half-step velocities, as in LAMMPS' nve/sphere.
    Solid spheres: \f$ m = \tfrac43\pi R^3\rho \f$,
    \f$ I = \tfrac25 m R^2 \f$.  A solver step is split into subSteps DEM
    steps (or, with 'auto', into as many as the time-step limit needs).

    Time-step limit (printed at the start, with a warning when the DEM
    step exceeds it):
    \f[
        \Delta t_{DEM} \le \min\left(f_R\,\Delta t_R,\;
            t_c(v_{imp})/n_c\right)
    \f]
    with the Rayleigh step \f$ \Delta t_R \f$ of the smallest particle of
    each material, the Hertz contact time \f$ t_c \f$ of the stiffest
    pair (particle-particle and particle-wall) at the impact speed
    \f$ v_{imp} \f$, \f$ f_R \f$ = rayleighFraction (EDEM guidance: 0.2 to
    0.4) and \f$ n_c \f$ = stepsPerContact.  The default impact speed is
    the largest of the particles' speed at the start, the free-fall speed
    over the domain's height along gravity and the walls' speed.

    Coupled two-way, the drag on a sphere is that of its slip with the
    liquid round it, and that liquid takes up the momentum the sphere
    gains: the solids' impulse goes back to the liquid at the end of the
    solver step, and within the step the drag sees the liquid's velocity
    of the step's start less that share (semi-implicit exchange),
    \f[
        \mathbf{f} = \beta\,\big(\mathbf{u}_f
            - M (\mathbf{v} - \mathbf{v}^0) - \mathbf{v}\big),
        \qquad M = \frac{(1 - \varepsilon)\rho_s}{\varepsilon\rho_f}
    \f]
    with M the local mass ratio of solids to liquid (the fluid fraction
    and the liquid's density at the sphere, from the coupling) and
    \f$ \mathbf{v}^0 \f$ the sphere's velocity at the step's start.  The
    slip then relaxes at the two-body rate \f$ \beta (1 + M)/m \f$ for
    any step (the sub-steps resolve half of \f$ m/(\beta (1 + M)) \f$).
    Held explicitly (M = 0) the slip would change by
    \f$ e^{-a}(1 + M) - M \f$ per step (a = dt beta/m), unstable for
    \f$ a > \ln((M + 1)/(M - 1)) \f$ when M > 1: dense, heavy solids
    (above about 60 wt% of quartz in water), where an 80 wt% slurry in a
    viscous liquid blew up in 50 steps.

    Rotational periodicity (the domain's rotationalPeriodicity in
    sphDemProperties, a sector of S about an axis standing for the whole):
    the particles live in the sector; one that drifts through a seam comes
    back through the other, turned by a sector angle, with its velocity,
    angular velocity and contact histories (pair and wall) turned with it,
    and the lists are built again.  The pair search and sweep see the
    images of the particles near the seams (sectorImages: positions,
    velocities and angular velocities turned); a pair of a particle and
    an image gives the particle its force and the image's source the
    reaction turned back.  Contacts across a seam are kept by (id, id,
    turn), so their histories survive the rebuilds as any other.  The
    forces are always stored per pair and gathered (the one-thread
    scatter would not turn the reactions): runs stay independent of the
    thread count and restarts bit-identical.  The walls must map onto
    themselves under the turn (cylinders about the axis, planes normal
    to it); loadOnWall gives the whole wall's load (the components along
    the axis times S), the wall loads written are the sector's.
    Coupled, the fluid forces held over the solver step turn with a
    wrapped particle, and its mean fluid force of the step goes back to
    the coupling in the frame of the step's start.

    Failure detection: an overlap beyond maxOverlap times the radius
    (smaller radius of a pair) stops the run (the solver then writes the
    last good state).

    Post-processing (every writeInterval solver steps):
      - postProcessing/<set>WallLoads/<startTime>/wallLoads.dat: force and
        torque of the particles on each wall (torque about the wall's
        centre, demWall.H, and its component along the motion axis) and
        the number of contacts, averaged over the DEM steps since the
        previous line;
      - postProcessing/<set>Contacts/<startTime>/contacts.dat: at the
        line's time, the number of particle-particle and particle-wall
        contacts, the mean contact numbers, the largest overlap [m] and
        overlap ratio, the kinetic energies and the number of list
        builds.

Usage
    The set's entry in constant/sphDemProperties:
    \verbatim
        particleSets { grains { model dem; } }
    \endverbatim

    constant/demProperties (the contact law, materials and interactions
    as materialTable.H documents):
    \verbatim
        normalModel      hertz;
        tangentialModel  mindlin;
        dampingModel     viscoelastic;
        rollingModel     epsd;
        allowAttraction  false;

        materials
        {
            quartz { density 2800; youngsModulus 1e7; poissonsRatio 0.3; }
            steel  { youngsModulus 2e11; poissonsRatio 0.3; }
        }
        interactions
        (
            default        { restitution 0.3; friction 0.5; rollingFriction 0.1; }
            (quartz steel) { restitution 0.3; friction 0.3; rollingFriction 0.1; }
        );

        grains                      // defaults for the set 'grains' (optional)
        {
            material    quartz;     // default: the first material with a density
            radius      2e-4;       // for particles without a radius [m]
        }

        subSteps        auto;       // DEM steps per solver step: N or auto
        timeStep                    // optional
        {
            rayleighFraction 0.3;
            stepsPerContact  20;
            impactVelocity   1;     // [m/s]
        }
        skin            4e-5;       // [m], optional
        reorderInterval 0;          // DEM steps, optional (0: never)
        reorderOrder    cell;       // optional: cell | hilbert
        maxOverlap      0.1;        // optional
        wallLoads       { writeInterval 10; }   // optional [solver steps]

        walls
        {
            floor { type plane; point (0 0 0); normal (0 0 1); material steel; }
        }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        subSteps        | DEM steps per solver step, or auto   | no       | auto
        timeStep.rayleighFraction | largest step / Rayleigh step | no     | 0.3
        timeStep.stepsPerContact  | fewest steps per Hertz contact | no   | 20
        timeStep.impactVelocity   | speed for the contact time [m/s] | no | see above
        skin            | Verlet-list skin [m]                 | no       | 0.1 d_max
        reorderInterval | DEM steps between reorderings by the model (0: never, the solver's sortInterval sorts) | no | 0
        reorderOrder    | cell (row-major cell order) or hilbert | no | cell
        maxOverlap      | overlap/radius that stops the run    | no       | 0.1
        wallLoads.writeInterval | solver steps between lines   | no       | 1
        walls           | dictionary of walls (demWall.H)      | no       | none
        \<set\>.material | material of particles without one  | no       | first with a density
        \<set\>.radius  | radius of particles without one [m]  | no       |
    \endtable

    Fields of the set: radius [m] and material (index into 'materials',
    int64) from the start state (fillParticles: scalarFields { radius
    2e-4; }) or the defaults above; angularVelocity [rad/s]; force [N] and
    torque [N m] of the last evaluation (kept for exact restarts).

SourceFiles
    dem.C
    demSweeps.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleModels_dem_H
#define slurry_particleModels_dem_H

#include "particleModel.H"
#include "materialTable.H"
#include "contactKernel.H"
#include "demWall.H"
#include "demPairContacts.H"
#include "demWallContacts.H"
#include "sectorImages.H"
#include "cellLinkedList.H"
#include "IOdictionary.H"
#include "OFstream.H"

#include <memory>

namespace Foam
{
namespace slurry
{
namespace particleModels
{

//- The DEM library's namespace (the class below is also called dem)
namespace demLib = Foam::slurry::dem;


/*---------------------------------------------------------------------------*\
                             Class dem Declaration
\*---------------------------------------------------------------------------*/

class dem
:
    public particleModel
{
public:

    //- Load of the particles on one wall (sums over DEM steps)
    struct wallLoad
    {
        vec3 force = vec3::Zero();
        vec3 torque = vec3::Zero();
        double nContacts = 0;
    };

    //- Fields of a fluid coupling on the set (null: absent): a force
    //  held over the step ('fluidForce' [N]: pressure gradient), and a
    //  drag beta (u_f - v) with beta ('dragCoefficient' [kg/s]) and u_f
    //  ('fluidVelocity' [m/s]) held, evaluated with the particle's
    //  velocity at every DEM step; the impulse of these fluid forces in
    //  the solver step, over its length, goes to 'dragForce' [N] for the
    //  fluid's reaction; 'fluidForceLast' keeps the fluid force of the
    //  last DEM step (its second half-kick falls in the next step)
    struct fluidLoad
    {
        const vec3* held = nullptr;
        const double* beta = nullptr;
        const vec3* fluidVelocity = nullptr;
        vec3* meanDrag = nullptr;
        vec3* last = nullptr;

        //- Semi-implicit exchange: the local mass ratio of solids to
        //  liquid M and the velocities at the solver step's start (null:
        //  the liquid's velocity held)
        const double* loading = nullptr;
        const vec3* startVelocity = nullptr;
    };

    //- A wall (or one triangle of it) near a particle
    struct wallCandidate
    {
        std::int32_t wall;
        std::int32_t triangle;      //!< -1 for a plane or cylinder
    };

    //- Periodic images for small separations: a displacement whose
    //  components are less than one box length (positions in the box)
    //  folded to the nearest image by one comparison per axis, instead of
    //  domainBox's rounding division (which any separation allows)
    struct periodicImage
    {
        bool any = false;
        bool axis[3] = {false, false, false};
        double L[3] = {0, 0, 0};
        double half[3] = {0, 0, 0};
        double lo[3] = {0, 0, 0};
        double hi[3] = {0, 0, 0};

        explicit periodicImage(const domainBox& box)
        {
            for (int a = 0; a < box.dimension(); ++a)
            {
                axis[a] = box.periodic(a);
                any = any || axis[a];
                L[a] = box.length()[a];
                half[a] = 0.5*L[a];
                lo[a] = box.min()[a];
                hi[a] = box.max()[a];
            }
        }

        //- The nearest image of d (|d_a| < L_a)
        void fold(vec3& d) const
        {
            for (int a = 0; a < 3; ++a)
            {
                if (axis[a])
                {
                    if (d[a] > half[a]) d[a] -= L[a];
                    else if (d[a] < -half[a]) d[a] += L[a];
                }
            }
        }

        //- Back into the box after a move of less than a box length;
        //  true if that was not enough (the caller wraps in full)
        bool wrap(vec3& x) const
        {
            bool outside = false;
            for (int a = 0; a < 3; ++a)
            {
                if (axis[a])
                {
                    if (x[a] >= hi[a]) x[a] -= L[a];
                    else if (x[a] < lo[a]) x[a] += L[a];
                    outside = outside || !(x[a] >= lo[a] && x[a] < hi[a]);
                }
            }
            return outside;
        }
    };

    //- What a listed pair needs that does not change between builds
    //  (compact: the pair sweep streams it)
    struct pairStatic
    {
        float gap;                  //!< |x_i - x_j| - R_i - R_j at the
                                    //   build, rounded down [m]
        std::uint32_t coeffs;       //!< index into the pair constants
    };


private:

    // Settings

        IOdictionary demDict_;
        demLib::materialTable table_;

        //- The kernel's constants of every material pair (n x n)
        std::vector<demLib::pairConstants> constants_;
        std::vector<std::unique_ptr<demLib::demWall>> walls_;

        int dim_;
        bool periodic_;
        periodicImage image_;

        //- Rotational periodicity of the domain (null: none) and the
        //  images across its seams
        std::shared_ptr<const sectorPeriodicity> sector_;
        std::unique_ptr<sectorImages> images_;

        //- Radii, velocities and angular velocities of the particles
        //  followed by their images (the pair search and sweep)
        std::vector<double> imageR_;
        std::vector<vec3> imageV_;
        std::vector<vec3> imageW_;

        //- DEM steps per solver step (0: auto)
        label subSteps_;

        scalar skinInput_;

        //- DEM steps between reorderings (0: never)
        label reorderInterval_;

        //- Reorder along a Hilbert curve (else in row-major cell order)
        bool reorderHilbert_;

        scalar maxOverlap_;
        scalar rayleighFraction_;
        scalar stepsPerContact_;
        scalar impactVelocityInput_;
        label loadInterval_;

        label defaultMaterial_;
        scalar defaultRadius_;


    // Derived at the start

        scalar Rmin_;
        scalar Rmax_;
        scalar skin_;
        scalar cellSize_;

        //- Whether the model reorders its set (reorderInterval_ > 0 and
        //  no coupling on the set)
        bool reorderSelf_;

        scalar rayleighStep_;
        word rayleighMaterial_;
        scalar contactTime_;
        std::string contactPair_;
        scalar impactVelocity_;
        scalar stepLimit_;
        bool stepLimitRestored_;

        //- Largest distance of a particle from each wall's motion origin
        std::vector<scalar> lever_;


    // Contact search

        std::unique_ptr<cellLinkedList> cells_;
        demLib::pairContactList pairs_;
        demLib::wallContactList wallContacts_;

        std::vector<std::size_t> candStart_;
        std::vector<wallCandidate> cands_;

        std::vector<vec3> xBuild_;

        //- Largest displacement of a particle since the last build
        double maxDisplacement_;
        std::vector<wallMotion::pose> pose_;
        std::vector<wallMotion::pose> poseBuild_;


    // Per particle (order of the last build)

        std::vector<double> mass_;
        std::vector<double> invMass_;
        std::vector<double> invInertia_;

        //- Rotational periodicity: the turn of each particle wrapped into
        //  the sector in this DEM step, and its turns since the solver
        //  step's start (the coupling's frame of the step)
        std::vector<int> wrapped_;
        std::vector<int> stepTurn_;

        //- Of the solver step (coupled): mass ratio of solids to liquid
        //  round each particle, and its velocity at the step's start
        std::vector<double> loading_;
        std::vector<vec3> startVelocity_;

        //- Force and torque sums of the pair sweep
        struct bodyLoad
        {
            vec3 F;
            vec3 T;
        };
        std::vector<bodyLoad> sums_;


    // Per listed pair

        std::vector<pairStatic> pairStatic_;

        //- Whether the pair touched at the last evaluation
        std::vector<std::uint8_t> pairTouch_;


    // Results of a sweep (several threads: per pair, then gathered)

        std::vector<vec3> pairForce_;
        std::vector<vec3> pairTorqueI_;
        std::vector<vec3> pairTorqueJ_;
        std::vector<std::vector<demLib::wallContactRecord>> wallBuffers_;

        std::size_t nPairContacts_;
        double maxPairOverlap_;
        double maxWallOverlap_;
        double maxWallRatio_;


    // State and accounting

        bool initialised_;
        scalar time_;
        std::vector<wallLoad> loadSum_;
        label loadSamples_;

        //- Load sums over the DEM steps of the last solver step
        std::vector<wallLoad> stepLoad_;
        label stepSamples_;

        //- Weight of one DEM step in the step's mean drag (1/substeps)
        double dragWeight_;
        label lastSubSteps_;

        //- DEM steps since the run's first step (kept in checkpoints: the
        //  reordering steps are counted from it)
        std::uint64_t nDemSteps_;
        std::unique_ptr<OFstream> loadFile_;
        std::unique_ptr<OFstream> contactFile_;


    // Private member functions

        void readSettings();
        void makeWalls();

        //- Check and complete the per-particle fields at the start
        void initialiseParticles();

        //- Time-step estimates (Rayleigh, Hertz)
        void estimateTimeStep();

        //- Pose of every wall at time t (pose_)
        void placeWalls(const scalar t);

        //- The reference-frame position of x seen by wall w
        vec3 toReference(const label w, const vec3& x) const
        {
            const wallMotion::pose& p = pose_[w];
            if (!walls_[w]->moving())
            {
                return x;
            }
            return
                p.rotation.transpose()*(x - p.origin)
              + walls_[w]->motion().origin();
        }

        //- Rebuild the pair list, the wall candidates and the per-particle
        //  constants; reindexed: the set was reordered or reloaded
        void rebuild(const bool reindexed);

        //- Rotational periodicity (demSector.C): bring every particle into
        //  the sector, its vectors turned with it (the start)
        void wrapIntoSector();

        //- The vector fields of the set that turn with a wrapped
        //  particle: velocity, angular velocity and the coupling's held
        //  ones (looked up once, before a particle loop)
        std::vector<vec3*> turningFields();

        //- A particle wrapped by k sector angles in a drift: its vectors
        //  (fields of turningFields()) turned with it
        void turnParticle
        (
            const std::size_t i,
            const int k,
            const std::vector<vec3*>& fields
        );

        //- After a drift in which particles wrapped: their contact
        //  histories re-keyed and turned
        void turnHistories();

        //- At the solver step's end: the mean fluid force of the step
        //  back into the frame of the step's start (the coupling spreads
        //  it round the positions of then)
        void turnDragToStepStart();

        void buildWallCandidates();

        //- Permute the set into the order of the search cells and rebuild
        //  (nothing if the order is unchanged)
        void reorder();

        //- Threads of the sweeps: all, or one below neighbourThreshold
        //  particles
        int nThreads() const;

        //- Gravity as the force, no torque: the start of a force sum
        //- The coupling's fields on the set
        fluidLoad fluidLoads();

        void resetForces();

        //- Overlap ratio of the deepest contact (pair or wall) and its
        //  description
        double deepestContact(std::string& where) const;

        //- Forces and torques at the current positions (and wall poses);
        //  dt advances the histories (0: evaluation only); kick: the
        //  second half kick of the step
        void computeForces(const scalar dt, const bool kick);

        //- Pair sweep (demSweeps.C)
        void pairSweep(const scalar dt);

        //- Gather, wall contacts and second half kick (demSweeps.C)
        void particleSweep(const scalar dt, const bool kick);

        //- One DEM step from time_ to t1 = time_ + h
        void step(const scalar t1, const scalar h);

        void writePostProcessing(const scalar t);


public:

    //- Runtime type information
    TypeName("dem");


    // Constructors

        dem
        (
            particleSet& set,
            const dictionary& dict,
            const solverContext& context
        );


    // Member functions

        const demLib::materialTable& materials() const { return table_; }
        const demLib::pairContactList& pairs() const { return pairs_; }
        const demLib::wallContactList& wallContacts() const
        {
            return wallContacts_;
        }

        //- The largest stable DEM step (estimate) [s]
        scalar stepLimit() const { return stepLimit_; }

        //- Search cell size, or 0 (no sorting by the solver) when the
        //  model orders its set itself
        scalar cutoff() const override
        {
            return reorderSelf_ ? 0 : cellSize_;
        }
        void start() override;
        scalar maxDeltaT() const override;
        void evolve(const scalar t, const scalar dt) override;
        std::string check() const override;
        std::vector<particleSet*> stateSets() override;
        void saveState(std::map<std::string, double>& s) const override;
        void restoreState(const std::map<std::string, double>& s) override;
        bool loadOnWall
        (
            const word& wallName,
            vec3& force,
            vec3& torque
        ) const override;
        void wallSurfaces
        (
            std::vector<vec3>& points,
            std::vector<std::vector<label>>& faces,
            std::vector<label>& index
        ) const override;
        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
