/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphDemSolver

Description
    The solver of sphDemFoam as a class, so that the application stays a
    few lines and tests can drive single steps.

    Reads constant/sphDemProperties (domain, gravity, the particle sets and
    the model that moves each), loads the state of the start time from
    <startTime>/particles.h5 (written by fillParticles or by a previous
    run), and then, each step:
      - keeps a copy of the state as the last good one (every
        lastGoodInterval steps),
      - sets the time step (fixed, or adjustable from the models' limits),
      - lets every model evolve its set,
      - checks every set for NaN and particles beyond the bounded faces of
        the domain (and asks the models for their own failure modes); on
        failure writes the last good state and stops with the reason,
      - sorts the particles by cell every sortInterval steps,
      - at write times writes the HDF5 checkpoint and the VTK files.

    A restart (startFrom latestTime) restores the exact time, step index,
    time step and model state from the checkpoint, so it continues bit for
    bit as if the run had never stopped.

Usage
    constant/sphDemProperties:
    \verbatim
        dimension       3;              // 2 or 3
        domain
        {
            min         (0 0 0);        // [m]
            max         (0.1 0.2 0.1);  // [m]
            periodic    (x z);          // periodic axes, may be ()
            rotationalPeriodicity   // optional: a sector of the geometry
            {                       // stands for the whole, for every
                axis    (0 0 1);    // set (sectorPeriodicity.H; SPH,
                angle   15;         // DEM and the coupling see images
            }                       // across the seams)
        }
        gravity         (0 -9.81 0);    // [m/s^2]
        sortInterval    50;             // optional, default 50 (0: never)
        lastGoodInterval 1;             // optional, default 1: the state
                                        // kept for a failing step's
                                        // report, every N steps (a
                                        // failure then writes a state
                                        // up to N - 1 steps older; the
                                        // copy costs about half a DEM
                                        // substep)
        particleSets
        {
            grains
            {
                model   ballistic;
                ballisticCoeffs { ... }
            }
        }
    \endverbatim

    system/controlDict: the usual entries; adjustTimeStep yes (with
    maxDeltaT) lets the models' stability limits set the step.

SourceFiles
    sphDemSolver.C
    sphDemSolverState.C
    sphDemSolverChecks.C
    sphDemSolverTimeStep.C
    sphDemSolverIO.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphDemSolver_H
#define slurry_sphDemSolver_H

#include "particleModel.H"
#include "sectorPeriodicity.H"
#include "particleSystem.H"
#include "sphDemCoupling.H"
#include "vtkParticleWriter.H"
#include "hdf5Checkpoint.H"
#include "IOdictionary.H"
#include "PtrList.H"
#include "Time.H"

#include <chrono>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class sphDemSolver Declaration
\*---------------------------------------------------------------------------*/

class sphDemSolver
{
    // Private data

        Time& runTime_;

        IOdictionary properties_;

        domainBox domain_;

        solverContext context_;

        label sortInterval_;

        //- Steps between copies of the last good state
        label lastGoodInterval_;

        bool adjustTimeStep_;
        scalar maxDeltaT_;

        //- Fixed step: the models' limit at the start, and whether the
        //  first step (the coupling's drag known) has been checked
        scalar startLimit_;
        bool firstStepChecked_;

        //- Write interval when writeControl is adjustableRunTime (else 0)
        scalar adjustableWriteInterval_;

        std::vector<std::unique_ptr<particleSet>> sets_;

        PtrList<particleModel> models_;

        PtrList<vtkParticleWriter> writers_;

        //- The sets and models on the run's registry, for function
        //  objects
        particleSystem system_;

        //- SPH-DEM coupling (if constant/couplingProperties asks for one)
        std::unique_ptr<sphDemCoupling> coupling_;

        //- Order of the models' steps: with a coupling the solids first
        std::vector<label> stepOrder_;
        label solidsIndex_;

        //- Checkpoint read at the start
        fileName startFile_;


        // Last good state

            std::vector<particleSet> lastGood_;
            hdf5Checkpoint::runState lastGoodState_;


        // Accounting

            using clock = std::chrono::steady_clock;
            clock::time_point wallStart_;
            label stepsTaken_;
            std::vector<double> modelSeconds_;
            double checkSeconds_;
            double sortSeconds_;
            double writeSeconds_;
            double backupSeconds_;


        // Warm start

            //- The run's flowScale velocity the motion was last scaled to
            //  (0: none yet)
            scalar warmStartVelocity_;


    // Private member functions

        static double secondsSince(const clock::time_point t0);

        //- "(x y z)" to 10 digits
        static std::string str(const vec3& v);

        //- sphDemProperties' controls and controlDict's time-step entries
        void readControls();

        //- Stop on run controls of controlDict that would hang the run,
        //  take no step or write nothing (sphDemSolverRunControls.C)
        void checkRunControls() const;

        void readSets();

        //- The coupling of constant/couplingProperties, if any, told to
        //  the models through the context; the solids step first
        void readCoupling();

        //- Print the effective set-up
        void writeSetUp() const;

        //- Copy the sets and the models' state as the last good state
        void keepLastGood();

        //- A warm start asked for by the run's flowScale (the viscometer's
        //  schedule): the motion of every set scaled by the ratio of its
        //  new velocity to the last (sphDemSolverWarmStart.C)
        void warmStart();

        //- The step's deltaT: adjustable, or the fixed one checked
        //  against the models' limits at the first step
        void setDeltaT();

        void loadState();

        //- Stop with a message if the initial state is not valid
        void checkInitialState() const;

        //- The same with the models' checks, once they have started
        void checkStartedModels() const;

        //- Describe the first invalid particle (empty: all good)
        std::string findInstability() const;

        //- Write the last good state, then stop with the reason
        [[noreturn]] void failUnstable(const std::string& why);

        hdf5Checkpoint::runState currentState() const;

        //- Move a time directory that holds only the function objects'
        //  state into its temporary name (sphDemSolverState.C)
        void stageFunctionObjectState(const word& timeName) const;

        //- Write <case>/<timeName> (particles.h5 and uniform/time) under
        //  a temporary name and rename it into place when complete
        void writeTimeDirectory
        (
            const word& timeName,
            const std::vector<const particleSet*>& sets,
            const hdf5Checkpoint::runState& state
        ) const;

        void writeWalls() const;

        void sortParticles();

        void checkTimeStep() const;

        scalar stableDeltaT() const;

        //- The adjustable time step: the models' limit, shortened so that
        //  the steps land on the next write time (a function of the time
        //  alone, so restarts take the same steps)
        scalar adjustedDeltaT() const;


public:

    // Constructors

        //- Read the case and load the state of the start time
        explicit sphDemSolver(Time& runTime);

        sphDemSolver(const sphDemSolver&) = delete;
        void operator=(const sphDemSolver&) = delete;


    //- Destructor: ends and removes the function objects, which refer to
    //  the particle system
    ~sphDemSolver();


    // Access

        const domainBox& domain() const { return domain_; }
        label nSets() const { return label(sets_.size()); }
        const particleSet& set(label i) const { return *sets_[i]; }


    // Evolution

        //- True while the end time is not reached (re-reading modified
        //  dictionaries; Time::run() would also execute the function
        //  objects, which evolve() executes after each step)
        bool run() const
        {
            runTime_.readModifiedObjects();
            return
                runTime_.value()
              < runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
        }

        //- Advance one step (and write if it is a write time)
        void evolve();

        //- Write checkpoint and VTK files of the current time
        void write();

        //- Print the cost split of the run
        void writeSummary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
