/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::twoBodySystem

Description
    A sphere against another sphere or against a plane wall, advanced by
    the kick-drift-kick (velocity-Verlet) steps of rigidBodies.H with the
    composed contact law of contactLaw.H and optional gravity: enough to
    run one impact, a rolling sphere or a sphere resting on an incline to
    completion with a chosen time step.  The validation tests of the
    contact physics use it; a DEM particle model loops the same pieces
    over its contact list.

    Free of OpenFOAM.  Forces at the initial state are evaluated on
    construction (without advancing the contact history).

Usage
    \verbatim
        contactLaw law;                         // hertz + mindlin + ...
        pairCoeffs c = table.pair(iMat, jMat);  // or filled by hand
        rigidSphere s = rigidSphere::solid(0.01, 2800, vec3(0, 0, 0.01));
        s.velocity = vec3(0, 0, -1);
        twoBodySystem sys(law, c, s, planeWall());
        const impactSummary r = sys.runImpact(1e-8, 1e-3);
    \endverbatim

SourceFiles
    twoBodySystem.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_twoBodySystem_H
#define slurry_granular_twoBodySystem_H

#include "rigidBodies.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

//- What runImpact measured
struct impactSummary
{
    bool completed = false;     //!< contact began and ended before maxTime
    double startTime = 0;       //!< overlap became > 0 (interpolated) [s]
    double endTime = 0;         //!< overlap returned to 0 (interpolated) [s]
    double maxOverlap = 0;      //!< [m]
    double maxNormalForce = 0;  //!< largest |F_n| [N]
    double maxFrictionRatio = 0;    //!< largest |F_t|/(mu_s |F_n|) [-]

    double duration() const { return endTime - startTime; }
};


/*---------------------------------------------------------------------------*\
                        Class twoBodySystem Declaration
\*---------------------------------------------------------------------------*/

class twoBodySystem
{
    // Private data

        contactLaw law_;
        pairCoeffs coeffs_;
        rigidSphere a_;
        rigidSphere b_;
        planeWall wall_;
        bool withWall_;
        vec3 gravity_;

        double Rstar_;
        double mstar_;

        contactHistory history_;
        contactKinematics kinematics_;
        contactForce contact_;
        double time_;


    // Private member functions

        //- Gravity plus contact at the current state; dt advances history
        void computeForces(const double dt);


public:

    // Constructors

        //- Sphere a against sphere b
        twoBodySystem
        (
            const contactLaw& law,
            const pairCoeffs& coeffs,
            const rigidSphere& a,
            const rigidSphere& b,
            const vec3& gravity = vec3::Zero()
        );

        //- Sphere a against a plane wall
        twoBodySystem
        (
            const contactLaw& law,
            const pairCoeffs& coeffs,
            const rigidSphere& a,
            const planeWall& wall,
            const vec3& gravity = vec3::Zero()
        );


    // Member functions

        //- Advance by one kick-drift-kick step
        void step(const double dt);

        //- Step until a contact has begun and ended, or until maxTime has
        //  passed; the contact start and end times are interpolated
        //  linearly between steps
        impactSummary runImpact(const double dt, const double maxTime);


    // Access

        double time() const { return time_; }
        const rigidSphere& sphere() const { return a_; }
        const rigidSphere& other() const { return b_; }
        const planeWall& wall() const { return wall_; }
        bool withWall() const { return withWall_; }
        double effectiveRadius() const { return Rstar_; }
        double effectiveMass() const { return mstar_; }
        const contactHistory& history() const { return history_; }

        //- Kinematics and force of the contact at the last evaluation
        const contactKinematics& kinematics() const { return kinematics_; }
        const contactForce& contact() const { return contact_; }
        bool inContact() const { return kinematics_.overlap > 0; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
