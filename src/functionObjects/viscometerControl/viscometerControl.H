/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscometerControl

Description
    The speed schedule of the virtual coaxial-cylinder viscometer, run by
    the solver when the case has constant/viscometerProperties: the bob
    (the walls whose motion is 'drive <bobWall>;') is ramped to each speed
    of 'speeds' in turn over 'rampTime'; after the ramp the bob torque is
    watched until it is steady (steadyStateDetector: window means whose
    remaining drift is below 'tolerance' at two windows in a row), its
    steady value is recorded, and the next speed begins.  The window is
    'windowFactor' times the gap's viscous relaxation time,
    tau = rho (Ro - Ri)^2/(pi^2 n mu_app) (the slowest mode of the gap,
    diffusing with the tangent viscosity n mu_app; in cupAndBob3D over the
    larger of the gap and the bottom gap), at least 'window':
    mu_app is the apparent viscosity of the first window's torque (power-law
    bob shear rate), n the slope d ln M/d ln Omega of the last two
    recorded speeds (0.3 before: a longer wait, never a short one), rho
    the mean density of the liquid (the sets with a pressure field).  At
    each record the gap Reynolds number Re = rho Omega Ri (Ro - Ri)/mu_app
    of the recorded torque is logged; above Taylor's limit
    (couetteRelations.H, 142 in the DIN gap) a warning says that the
    laminar Couette flow that flowCurve's relations assume does not hold
    there.  After the last
    speed the run writes and ends.  A speed that is not steady after 'maxTime' is recorded with
    steady = 0 and a warning at the end of the window under way then (so
    the value is the latest window's mean, not one window older: a speed
    may run up to a window past maxTime).

    The bob torque is the sum over the particle models (SPH pressure and
    viscous loads, DEM contacts) of the torque about the bob axis (z
    through the origin), with the sign of the torque that turns the bob,
    scaled to the whole bob of immersed length 'length':
      - annulus2D: the 2D torque per metre of depth times length (the
        solids' torque per metre: theirs over the coupling's 'depth', the
        layer they stand for),
      - slab3D: times length over the periodic depth of the domain,
      - sector3D: as slab3D, the models giving the torque of the whole
        ring of sectors (rotational periodicity);
      - cupAndBob3D: as it is, the whole bob with its end face (end
        effects included; flowCurve's endCorrection takes them out).

    Writes
      - postProcessing/viscometer/<startTime>/torque.dat: every step,
        time, speed index, target rpm, omega(t), bob torque, and the part
        of each particle set (the liquid's stress, the contacts of the
        solids, their lubrication films included), then the parts of
        those columns that the solids' suspension stress gives: of a
        liquid's, its mixture viscosity ('<set>.suspension',
        suspensionViscosity); of the solids', their lubrication films
        ('<set>.lubrication', lubricationSystem);
      - postProcessing/viscometer/<startTime>/steadyTorque.dat: one row per
        recorded speed (rpm, omega, torque, torqueStd, tStart, tEnd,
        steady, windowStart), rewritten at each record, the input of
        flowCurve.
    Its state (speed index, partial window sums, drive knots, records) is
    in the checkpoints: a restart continues the schedule exactly.

    With 'speedOfSound perSpeed' the schedule gives the run its flowScale
    for each speed (the bob's surface speed Omega Ri across the gap Ro -
    Ri, and the Mach number 'mach'; during a ramp the larger of the two
    speeds): the SPH liquid's speed of sound then follows it
    (flowSoundSpeed.H: the inertial, viscous and hydrostatic bounds), so
    that a slow speed is not run at the acoustic time step of the fastest.
    'fixed' (default) keeps constant/sphProperties' speed of sound.
    'warmStart yes' (with perSpeed) goes to each speed after the first at
    once instead of over a ramp, and the solver scales the motion of every
    set by the ratio of the speeds (sphDemSolver::warmStart): exact for a
    power-law liquid, whose Couette profile is proportional to the speed.

Usage
    constant/viscometerProperties (entries read here; viscometerSetup and
    flowCurve read the geometry entries too):
    \verbatim
        scene        annulus2D;   // annulus2D slab3D sector3D cupAndBob3D
        innerRadius  0.01333;     // bob [m]          (1)
        outerRadius  0.014459;    // cup [m]          (1)
        length       0.04;        // immersed bob length [m] (1)
        speeds       (3.5 6.76 13.05 25.2 48.7 94 181.5 350);   // [rpm] (1)
        rampTime     0.005;       // [s]
        bobWall      bob;         // wall (and drive) name, default bob
        speedOfSound perSpeed;    // optional: fixed (default) | perSpeed
        mach         0.1;         // optional, perSpeed: Mach number kept
        warmStart    yes;         // optional, perSpeed: scale, not ramp (no)
        steadyState
        {
            window       0.002;   // shortest window [s]
            windowFactor 0.5;     // window / viscous relaxation time
            tolerance    0.003;   // relative remaining drift
            maxTime      0.5;     // [s] per speed after the ramp
        }
    \endverbatim
    (1) Optional: DIN 53019 proportions and the paper's eight speeds by
        default (viscometerSpec, the reader of viscometerSetup and
        flowCurve too).

SourceFiles
    viscometerControl.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometerControl_H
#define slurry_viscometerControl_H

#include "particleModel.H"
#include "steadyStateDetector.H"
#include "wallDrive.H"
#include "domainBox.H"
#include "IOdictionary.H"
#include "OFstream.H"

#include <memory>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                      Class viscometerControl Declaration
\*---------------------------------------------------------------------------*/

class viscometerControl
{
public:

    //- The steady result of one speed
    struct record
    {
        scalar rpm;
        scalar omega;
        scalar torque;
        scalar torqueStd;
        scalar tStart;
        scalar tEnd;
        bool steady;

        //- Start of the window torque and torqueStd are over
        scalar windowStart;
    };


private:

    // Private data

        const Time& runTime_;
        IOdictionary dict_;

        word scene_;
        scalar innerRadius_;
        scalar outerRadius_;
        scalar length_;

        //- The length the slowest viscous mode diffuses over: the gap, or
        //  the bottom gap under the bob (cupAndBob3D) when longer
        scalar relaxationLength_;

        //- Coupled solids (null: none) and, in 2D, the thickness of the
        //  layer they stand for (the coupling's depth; 1 in 3D)
        const particleSet* solids_;
        scalar layerDepth_;
        std::vector<scalar> rpm_;
        scalar rampTime_;
        word bobWall_;
        scalar maxTime_;
        scalar minWindow_;
        scalar windowFactor_;

        //- The window of the current speed is set from its first one
        bool windowSet_;

        //- Whole-bob torque per torque of the models
        scalar torqueScale_;

        std::shared_ptr<wallDrive> drive_;
        steadyStateDetector detector_;

        //- Index of the speed being measured (size of rpm_: done)
        label stage_;

        //- Time the ramp of the current speed began
        scalar stageStart_;

        std::vector<record> records_;

        std::unique_ptr<OFstream> torqueFile_;

        //- speedOfSound perSpeed: the Mach number kept (0: fixed)
        scalar mach_;

        //- Scale the motion to each new speed instead of ramping
        bool warmStart_;


    // Private member functions

        static scalar radPerSecond(const scalar rpm);

        void beginStage(const scalar t);

        fileName outputDir() const;

        void writeRecords() const;

        //- Flow index n from the last two recorded speeds (0.3 before
        //  them) and the apparent viscosity at the bob [Pa s] for a
        //  torque at the current speed (power-law bob shear rate)
        scalar apparentViscosity(const scalar torque, scalar& n) const;

        //- Mean density of the liquid (the sets with a pressure field),
        //  0 without one
        static scalar meanLiquidDensity
        (
            const std::vector<const particleSet*>& sets
        );

        //- Viscous relaxation time of the gap for a torque at the current
        //  speed, with the liquid's density rho
        scalar relaxationTime(const scalar torque, const scalar rho) const;

        //- Log the gap Reynolds number for a torque at the current speed,
        //  with a warning above Taylor's limit
        void checkLaminar(const scalar torque, const scalar rho) const;

        //- speedOfSound perSpeed: the run's flowScale for the speed at t
        //  (viscometerControlFlowScale.C)
        void setFlowScale(const scalar t) const;

        //- Read 'speedOfSound' and 'mach'
        void readSoundSpeed();


public:

    // Constructors

        //- Read constant/viscometerProperties
        viscometerControl(const Time& runTime, const domainBox& domain);


    // Member functions

        //- True if the case has constant/viscometerProperties
        static bool present(const Time& runTime);

        //- The coupling's solids and the depth of their layer (the
        //  solver, which owns both, tells): the torque of the solids of a
        //  2D layer that deep is theirs over the depth, per metre
        void setSolids(const particleSet* solids, const scalar layerDepth);

        //- Begin the schedule on a fresh start (a restart restored it)
        void start(const scalar t, const bool freshStart);

        //- After the step that ended at t (of length dt): sample the bob
        //  torque, record a steady speed, begin the next
        void update
        (
            const scalar t,
            const scalar dt,
            const PtrList<particleModel>& models,
            const std::vector<const particleSet*>& sets
        );

        //- Every speed is recorded
        bool finished() const { return stage_ >= label(rpm_.size()); }

        const std::vector<record>& records() const { return records_; }

        void saveState(std::map<std::string, double>& s) const;
        void restoreState(const std::map<std::string, double>& s);

        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
