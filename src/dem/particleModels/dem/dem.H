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

    Contact search: a Verlet list of the pairs within a skin
    (pairContactList), evaluated a SIMD pack at a time, bit for bit the
    same for any thread count and over restarts; histories kept by
    particle id; memory in the solver's cell order or the model's own
    (reorderInterval) (demSearch.C, demSweeps.C).  Integration: velocity
    Verlet, solver steps split into DEM steps (demIntegration.C), whose
    limit comes from the Rayleigh step and the Hertz contact time
    (demTimeStep.C).

    Lubrication (optional, 'lubrication'; lubricationSettings.H): the
    near-field films of the liquid between spheres and between spheres
    and walls, integrated implicitly in every DEM step (demLubrication.C).

    Coupled two-way, the drag is exchanged semi-implicitly with the
    liquid round each sphere (demIntegration.C).

    Rotational periodicity (the domain's rotationalPeriodicity in
    sphDemProperties): the particles live in the sector, with images
    across its seams (sectorImages) in the pair search and sweep
    (demSector.C).

    Failure detection: an overlap beyond maxOverlap times the radius
    (smaller radius of a pair) stops the run (the solver then writes the
    last good state).

    Post-processing (every writeInterval solver steps): the wall loads
    and the contact statistics (demOutput.C).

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
        lubrication     { hOuter 0.2; }         // optional (lubricationSettings.H)

        walls
        {
            floor { type plane; point (0 0 0); normal (0 0 1); material steel; }
        }
    \endverbatim

    Every entry but the materials is optional; subSteps auto, rayleighFraction
    0.3, stepsPerContact 20, skin 0.1 d_max (plus the lubrication's reach),
    reorderInterval 0 (the solver's sortInterval sorts), reorderOrder cell,
    maxOverlap 0.1, wallLoads.writeInterval 1, no walls, no lubrication;
    a set's material the first with a density.

    Fields of the set: radius [m] and material (index into 'materials',
    int64) from the start state (fillParticles: scalarFields { radius
    2e-4; }) or the defaults above; angularVelocity [rad/s]; force [N] and
    torque [N m] of the last evaluation (kept for exact restarts).

SourceFiles
    dem.C
    demSettings.C
    demParticles.C
    demWalls.C
    demTimeStep.C
    demSearch.C
    demIntegration.C
    demSweeps.C
    demSector.C
    demOutput.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleModels_dem_H
#define slurry_particleModels_dem_H

#include "particleModel.H"
#include "particleFields.H"
#include "materialTable.H"
#include "demSettings.H"
#include "periodicImage.H"
#include "demRecords.H"
#include "contactKernel.H"
#include "demWall.H"
#include "pairContactList.H"
#include "wallContactList.H"
#include "sectorImages.H"
#include "cellLinkedList.H"
#include "lubricationState.H"
#include "IOdictionary.H"
#include "OFstream.H"

#include <memory>

namespace Foam
{
namespace slurry
{
namespace particleModels
{

/*---------------------------------------------------------------------------*\
                             Class dem Declaration
\*---------------------------------------------------------------------------*/

class dem
:
    public particleModel
{
public:

    // The records of the model (demRecords.H)

        typedef granular::wallLoad wallLoad;
        typedef granular::fluidLoad fluidLoad;
        typedef granular::wallCandidate wallCandidate;
        typedef granular::bodyLoad bodyLoad;
        typedef granular::pairStatic pairStatic;


private:

    //- The arrays of the particle sweep (demSweeps.C)
    struct particleArrays;


    // Settings

        IOdictionary demDict_;
        granular::materialTable table_;
        const granular::demSettings settings_;

        //- The kernel's constants of every material pair (n x n)
        std::vector<granular::pairConstants> constants_;
        std::vector<std::unique_ptr<granular::demWall>> walls_;

        int dim_;
        bool periodic_;
        granular::periodicImage image_;

        //- Rotational periodicity of the domain (null: none) and the
        //  images across its seams (of positive turns)
        std::shared_ptr<const sectorPeriodicity> sector_;
        std::unique_ptr<sectorImages> images_;

        //- Radii, velocities and angular velocities of the particles
        //  followed by their images (the pair search and sweep)
        std::vector<double> imageR_;
        std::vector<vec3> imageV_;
        std::vector<vec3> imageW_;


    // Derived at the start

        scalar Rmin_;
        scalar Rmax_;
        scalar skin_;
        scalar cellSize_;

        //- Whether the model reorders its set (reorderInterval > 0 and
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
        granular::pairContactList pairs_;
        granular::wallContactList wallContacts_;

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
        std::vector<bodyLoad> sums_;


    // Per listed pair

        std::vector<pairStatic> pairStatic_;

        //- Whether the pair touched at the last evaluation
        std::vector<std::uint8_t> pairTouch_;


    // Results of a sweep (several threads: per pair, then gathered)

        std::vector<vec3> pairForce_;
        std::vector<vec3> pairTorqueI_;
        std::vector<vec3> pairTorqueJ_;
        std::vector<std::vector<granular::wallContactRecord>> wallBuffers_;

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

        //- DEM steps of the run (checkpointed: reorderings count from it)
        std::uint64_t nDemSteps_;

        //- The lubrication forces (none without the entry) and the last
        //  step's outcome (demLubrication.C)
        granular::lubricationState lubrication_;
        std::unique_ptr<OFstream> loadFile_;
        std::unique_ptr<OFstream> contactFile_;


    // Private member functions

        // Set-up (dem.C, demParticles.C)

            //- The kernel's constants of every material pair
            void makePairConstants();

            //- The fields of the set
            void addFields();

            //- Check and complete the per-particle fields at the start:
            //  radii, their defaults and materials of the particles
            void initialiseParticles();
            void checkParticles();

            //- Skin and search cells from the radii
            void sizeSearch();


        // Walls (demWalls.C)

            void makeWalls();

            //- Levers of the walls' displacement bound, search grids
            void measureWalls();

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

            void buildWallCandidates();

            //- Whether a wall and a particle together may have closed the
            //  skin (dMax: the particles' largest displacement)
            bool wallsNeedRebuild(const double dMax) const;

            //- The wall loads and the deepest wall contact of the sweep;
            //  the loads summed when dt > 0
            void sumWallLoads(const scalar dt);


        // Time step (demTimeStep.C)

            //- Time-step estimates (Rayleigh, Hertz)
            void estimateTimeStep();

            //- Impact speed without an input: the particles' vMax, free
            //  fall over the domain and the walls' speeds
            double defaultImpactVelocity(const double vMax) const;

            //- Rayleigh step and Hertz contact time of the smallest
            //  particle of each material (Rm: VGREAT if absent)
            void contactLimits(const std::vector<double>& Rm);

            //- DEM steps in a solver step of dt
            label subStepsFor(const scalar dt);

            //- The DEM step against its limit (a warning)
            void checkStepLimit() const;


        // Contact search (demSearch.C)

            //- Rebuild the pair list, the wall candidates and the
            //  per-particle constants; reindexed: the set was reordered
            //  or reloaded
            void rebuild(const bool reindexed);

            void makeCells();

            //- Masses, inverse masses and inertias (images' masses too)
            void setMasses();

            //- Material pair and gap at the build of every listed pair
            void setPairStatics(const vec3* xAll, const double* Rall);

            //- Permute the set into the search cells' order and rebuild
            void reorder();


        // Rotational periodicity (demSector.C)

            //- Bring every particle into the sector, its vectors turned
            //  with it (the start)
            void wrapIntoSector();

            //- The vector fields of the set that turn with a wrapped
            //  particle: velocity, angular velocity and the coupling's
            //  held ones (looked up once, before a particle loop)
            std::vector<vec3*> turningFields();

            //- A particle wrapped by k sector angles in a drift: its
            //  vectors (fields of turningFields()) turned with it
            void turnParticle(std::size_t i, int k, const std::vector<vec3*>& fields);

            //- After a drift in which particles wrapped: their contact
            //  histories re-keyed and turned
            void turnHistories();

            //- At the step's end: the step's mean fluid force back into
            //  the frame of its start (where the coupling spreads it)
            void turnDragToStepStart();


        // Lubrication (demLubrication.C)

            //- Read 'lubrication' (at the start: the coupling is known)
            void startLubrication();

            //- The implicit lubrication step over the DEM step h
            void lubricate(const scalar h);

            //- The list's skin less the reach of the lubrication forces
            double contactSkin() const { return skin_ - lubrication_.reach(Rmax_); }


        // Integration (demIntegration.C)

            //- The coupling's fields on the set (null: uncoupled)
            fluidLoad fluidLoads();

            //- The set is the solids of a coupling (of a two-way one)
            bool coupled() const { return context_.coupling.solids == &set_; }
            bool twoWay() const { return coupled() && context_.coupling.twoWay; }

            //- Coupled: the mass ratios and start velocities of the step
            void beginCoupledStep();

            void resetForces();

            //- Forces and torques at the current positions (and wall
            //  poses); dt advances the histories (0: evaluation only);
            //  kick: the second half kick of the step
            void computeForces(const scalar dt, const bool kick);

            //- First half kick, lubrication and drift over h, the force
            //  sums started;
            //  the largest squared displacement since the build, and
            //  whether a particle wrapped into the sector
            bool kickAndDrift(const scalar h, double& maxDisp2);

            //- One DEM step from time_ to t1 = time_ + h
            void step(const scalar t1, const scalar h);


        // Sweeps (demSweeps.C)

            //- Threads of the sweeps: all, or one below
            //  neighbourThreshold particles
            int nThreads() const;

            //- Pair sweep
            void pairSweep(const scalar dt);

            //- Gather, wall contacts and second half kick
            void particleSweep(const scalar dt, const bool kick);

            //- The pair forces on particle p (and on its images) added
            //  to its sums
            void gatherPairs
            (
                const particleArrays& a,
                const std::size_t p,
                vec3& Fp,
                vec3& Tp
            ) const;

            //- The contacts of particle p at xp, as a sphere of radius R,
            //  with its candidate walls appended to buf
            void findWallContacts
            (
                const vec3& xp,
                const double R,
                const std::size_t p,
                std::vector<granular::wallContactRecord>& buf,
                std::vector<std::int32_t>& tris,
                std::vector<surfaceContact>& found
            ) const;

            //- The forces of the wall contacts buf[r0 ..) of particle p
            //  (their histories advanced by dt) added to its sums
            void wallForces
            (
                const particleArrays& a,
                const std::size_t p,
                std::vector<granular::wallContactRecord>& buf,
                const std::size_t r0,
                const scalar dt,
                vec3& Fp,
                vec3& Tp
            ) const;


        // Output (demOutput.C)

            //- Overlap ratio of the deepest contact (pair or wall) and its
            //  description
            double deepestContact(std::string& where) const;

            //- A new file postProcessing/<set><kind>/<startTime>/<file>
            std::unique_ptr<OFstream> postProcessingFile(const word& kind, const word& file) const;

            void writePostProcessing(const scalar t);
            void writeWallLoads(const scalar t);
            void writeContacts(const scalar t);
            void writeSearchInfo(Ostream& os) const;
            void writeTimeStepInfo(Ostream& os) const;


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

        const granular::materialTable& materials() const { return table_; }
        const granular::pairContactList& pairs() const { return pairs_; }
        const granular::wallContactList& wallContacts() const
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
        bool loadOnWall(const word& wall, vec3& force, vec3& torque) const override;

        //- The part of the loads that the lubrication films give
        bool loadPartOnWall
        (
            const word& wall, word& part, vec3& force, vec3& torque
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
