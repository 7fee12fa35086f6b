/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    The composed DEM contact law and its per-contact kernel pairForce():
    plain structs and one inline function, free of OpenFOAM and of virtual
    calls, so that a hot loop calls it once per contact after one table
    lookup of the pair's coefficients (materialTable).

    A contact is the sum of independent parts (LAMMPS GRANULAR style:
    composed, never one class per combination):

      - normal       hertz:    \f$ F_n^{el} = \tfrac43 Y^*\sqrt{R^*}
                               \delta_n^{3/2} \f$
      - damping      viscoelastic: \f$ -\gamma_n v_n \f$ on the normal and
                               \f$ -\gamma_t v_t \f$ on the tangential
                               force (hertzMindlin.H), or none
      - tangential   mindlin:  \f$ F_t = -k_t \delta_t - \gamma_t v_t \f$
                               with the tangential overlap
                               \f$ \delta_t \f$ kept per contact, or none
      - rolling      epsd, constantTorque or none

    Sign conventions: body i and body j (j may be a wall); the unit normal
    n points from j to i; the overlap \f$ \delta_n > 0 \f$ in contact; the
    relative velocity is that of i's contact point minus j's, so that
    \f$ v_n = n\cdot v_{rel} < 0 \f$ on approach.  The returned force acts
    on i (on j: minus it).

    Normal force.  \f$ F_n = k_n \delta_n - \gamma_n v_n \f$.  Near the end
    of a contact the damping term can make it negative (attractive).  With
    allowAttraction true it is kept and the input restitution e is
    recovered exactly (an exact property of this Hertzian damping form, see
    Antypov & Elliott 2011); with allowAttraction false (the usual choice)
    it is clipped at zero, the bodies separate a little early and the
    restitution obtained with the same beta is higher than the input, e.g.
    \verbatim
        e input             0.1    0.3    0.5    0.7    0.9
        e, clipped force    0.253  0.397  0.550  0.718  0.902
    \endverbatim
    and materialTable calibrates beta to the clipped force on request
    (calibrateRestitution yes, restitutionCalibration.H): the kernel is
    the same, only the coefficient differs.

    Tangential force.  Each step the stored overlap \f$ \delta_t \f$ is
    first rotated into the current tangent plane (its normal component is
    removed and it is rescaled to keep its magnitude), then incremented by
    \f$ v_t \Delta t \f$.  Coulomb limit \f$ |F_t| \le \mu_s |F_n| \f$:
    when the spring force \f$ k_t |\delta_t| \f$ exceeds it, the contact
    slides, the stored overlap is truncated to
    \f$ |\delta_t| = \mu_s |F_n| / k_t \f$ and the force is the spring force
    at the limit (no tangential damping while sliding); otherwise the
    damped force is used, capped at the limit.

    Rolling resistance acts on the rolling part of the relative angular
    velocity \f$ \omega_r = \omega_{rel} - (\omega_{rel}\cdot n) n \f$
    (\f$ \omega_{rel} = \omega_i - \omega_j \f$; twisting is not resisted):
      - epsd (elastic-plastic spring-dashpot without the dashpot, Iwashita
        & Oda 1998, Ai et al. 2011, DESIGN eq 13):
        \f$ M_r \leftarrow M_r - k_r \omega_r \Delta t \f$,
        \f$ k_r = k_t R^{*2} \f$, \f$ |M_r| \le \mu_r R^* |F_n| \f$; the
        stored torque is rotated into the tangent plane like
        \f$ \delta_t \f$.  A sphere at rest rocks slightly on the spring.
      - constantTorque (constant directional torque, Ai's model A):
        \f$ M_r = -\mu_r R^* |F_n|\, \omega_r/|\omega_r| \f$ (zero when
        \f$ \omega_r = 0 \f$; it chatters about \f$ \omega_r = 0 \f$ once a
        body has stopped rolling).
    Rolling on a plane with either model decelerates a solid sphere at
    \f$ \tfrac57 \mu_r g \f$ while the torque is fully mobilised.

    Torques: the tangential force acts at the contact point, at distance
    leverI from i's centre along -n and leverJ from j's along +n; the
    rolling torque acts on i and its opposite on j.

    Usage (the pattern of a contact sweep):
    \verbatim
        const pairCoeffs& c = table.pair(materialI, materialJ);
        const contactKinematics k = makeKinematics
        (
            n, overlap, leverI, vI, omegaI, leverJ, vJ, omegaJ
        );
        const contactForce f =
            pairForce(law, c, effectiveRadius(Ri, Rj),
                      effectiveMass(mi, mj), k, dt, history);
    \endverbatim

    References:
    \verbatim
        Ai, J., Chen, J.-F., Rotter, J.M., Ooi, J.Y. (2011). Assessment of
        rolling resistance models in discrete element simulations. Powder
        Technology, 206, 269-282.

        Antypov, D., Elliott, J.A. (2011). On an analytical solution for
        the damped Hertzian spring. EPL, 94, 50004.

        Iwashita, K., Oda, M. (1998). Rolling resistance at contacts in
        simulation of shear band development by DEM. Journal of
        Engineering Mechanics, 124, 285-292.
    \endverbatim

See also
    hertzMindlin.H, materialTable.H, twoBodySystem.H

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_contactLaw_H
#define slurry_granular_contactLaw_H

#include "hertzMindlin.H"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace Foam
{
namespace slurry
{

//- Three-component vector: the same declaration as in particleField.H (a
//  redeclaration of the same alias is allowed), so that this header needs
//  nothing of libslurryCore
using vec3 = Eigen::Vector3d;

namespace granular
{


// * * * * * * * * * * * * * * * * Model parts * * * * * * * * * * * * * * //

enum class normalModel { hertz };
enum class tangentialModel { none, mindlin };
enum class dampingModel { none, viscoelastic };
enum class rollingModel { none, epsd, constantTorque };


//- Which parts of the contact law are active (same for every pair)
struct contactLaw
{
    normalModel normal = normalModel::hertz;
    tangentialModel tangential = tangentialModel::mindlin;
    dampingModel damping = dampingModel::viscoelastic;
    rollingModel rolling = rollingModel::none;

    //- Keep an attractive total normal force near the end of a contact
    //  (true: input restitution recovered; false: clipped at zero)
    bool allowAttraction = false;
};


//- Coefficients of one material pair (indexed by material indices)
struct pairCoeffs
{
    double Ystar = 0;           //!< effective Young's modulus [Pa]
    double Gstar = 0;           //!< effective shear modulus [Pa]
    double restitution = 1;     //!< input normal restitution e [-]
    double beta = 0;            //!< ln e/sqrt(ln^2 e + pi^2) [-]
    double friction = 0;        //!< sliding friction mu_s [-]
    double rollingFriction = 0; //!< rolling friction mu_r [-]
};


//- What a contact remembers from step to step
struct contactHistory
{
    vec3 tangentialOverlap = vec3::Zero();  //!< delta_t [m]
    vec3 rollingTorque = vec3::Zero();      //!< EPSD spring torque [N m]

    void reset()
    {
        tangentialOverlap.setZero();
        rollingTorque.setZero();
    }
};


//- Relative kinematics of a contact (see makeKinematics)
struct contactKinematics
{
    vec3 normal = vec3::UnitZ();        //!< unit normal, from j to i
    double overlap = 0;                 //!< delta_n [m], > 0 in contact
    double normalVelocity = 0;          //!< n.v_rel [m/s], < 0 approaching
    vec3 tangentialVelocity = vec3::Zero();   //!< v_rel - v_n n [m/s]
    vec3 relativeAngularVelocity = vec3::Zero();  //!< omega_i - omega_j
    double leverI = 0;                  //!< centre of i to contact point [m]
    double leverJ = 0;                  //!< centre of j to contact point [m]
};


//- Result of pairForce
struct contactForce
{
    vec3 force = vec3::Zero();          //!< on i [N] (on j: -force)
    vec3 torqueI = vec3::Zero();        //!< on i about its centre [N m]
    vec3 torqueJ = vec3::Zero();        //!< on j about its centre [N m]
    double normalForce = 0;             //!< signed normal force on i [N]
    vec3 tangentialForce = vec3::Zero();    //!< on i [N]
    vec3 rollingTorque = vec3::Zero();  //!< on i [N m]
    bool sliding = false;               //!< Coulomb limit reached
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

//- Rotate v into the plane normal to the unit vector n, keeping |v|
inline vec3 rotateIntoPlane(const vec3& v, const vec3& n)
{
    const double mag2 = v.squaredNorm();
    if (mag2 == 0)
    {
        return v;
    }
    vec3 p = v - v.dot(n)*n;
    const double pmag2 = p.squaredNorm();
    if (pmag2 == 0)
    {
        // v was along n: no tangent direction to keep
        return vec3::Zero();
    }
    p *= std::sqrt(mag2/pmag2);
    return p;
}


//- Relative kinematics from the bodies' velocities and angular velocities
//  (i's contact point at -leverI n from its centre, j's at +leverJ n)
inline contactKinematics makeKinematics
(
    const vec3& n,
    const double overlap,
    const double leverI,
    const vec3& vI,
    const vec3& omegaI,
    const double leverJ,
    const vec3& vJ,
    const vec3& omegaJ
)
{
    contactKinematics k;
    k.normal = n;
    k.overlap = overlap;
    k.leverI = leverI;
    k.leverJ = leverJ;
    const vec3 vRel =
        (vI - leverI*omegaI.cross(n)) - (vJ + leverJ*omegaJ.cross(n));
    k.normalVelocity = vRel.dot(n);
    k.tangentialVelocity = vRel - k.normalVelocity*n;
    k.relativeAngularVelocity = omegaI - omegaJ;
    return k;
}


//- Force and torques of one contact; updates its history.  A contact with
//  overlap <= 0 returns zero and resets the history.  dt = 0 evaluates
//  the force without advancing the history (initial force evaluation).
inline contactForce pairForce
(
    const contactLaw& law,
    const pairCoeffs& c,
    const double Rstar,
    const double mstar,
    const contactKinematics& k,
    const double dt,
    contactHistory& h
)
{
    contactForce out;
    const double delta = k.overlap;
    if (!(delta > 0))
    {
        h.reset();
        return out;
    }
    const vec3& n = k.normal;

    // Contact radius sqrt(R* delta): shared by every stiffness
    const double a = std::sqrt(Rstar*delta);

    // Normal: Hertz (the only normal model)
    double Fn = (4.0/3.0)*c.Ystar*a*delta;

    const bool damped = (law.damping == dampingModel::viscoelastic);
    double gammaT = 0;
    if (damped)
    {
        const double gammaN = viscoelasticDamping(c.beta, 2*c.Ystar*a, mstar);
        gammaT = viscoelasticDamping(c.beta, 8*c.Gstar*a, mstar);
        Fn -= gammaN*k.normalVelocity;
    }
    if (!law.allowAttraction && Fn < 0)
    {
        Fn = 0;
    }
    const double FnAbs = std::fabs(Fn);

    // Mindlin stiffness (also sets the EPSD rolling stiffness)
    const double kt = 8*c.Gstar*a;

    // Tangential
    vec3 Ft = vec3::Zero();
    if (law.tangential == tangentialModel::mindlin)
    {
        vec3& s = h.tangentialOverlap;
        s = rotateIntoPlane(s, n);
        s += k.tangentialVelocity*dt;

        const double FtMax = c.friction*FnAbs;
        const vec3 Fspring = -kt*s;
        const double FspringMag = Fspring.norm();

        if (FspringMag > FtMax)
        {
            // Gross sliding: truncate the stored overlap to the limit
            const double ratio = FtMax/FspringMag;
            s *= ratio;
            Ft = Fspring*ratio;
            out.sliding = true;
        }
        else
        {
            Ft = Fspring;
            if (damped)
            {
                Ft -= gammaT*k.tangentialVelocity;
            }
            const double FtMag = Ft.norm();
            if (FtMag > FtMax)
            {
                Ft *= FtMax/FtMag;
                out.sliding = true;
            }
        }
    }
    else
    {
        h.tangentialOverlap.setZero();
    }

    // Rolling resistance
    vec3 Mr = vec3::Zero();
    if (law.rolling != rollingModel::none)
    {
        const vec3& w = k.relativeAngularVelocity;
        const vec3 wr = w - w.dot(n)*n;
        const double MrMax = c.rollingFriction*Rstar*FnAbs;

        if (law.rolling == rollingModel::epsd)
        {
            vec3& M = h.rollingTorque;
            M = rotateIntoPlane(M, n);
            M -= (kt*Rstar*Rstar*dt)*wr;
            const double Mmag = M.norm();
            if (Mmag > MrMax)
            {
                M *= MrMax/Mmag;
            }
            Mr = M;
        }
        else
        {
            const double wmag = wr.norm();
            if (wmag > 0)
            {
                Mr = (-MrMax/wmag)*wr;
            }
        }
    }

    out.normalForce = Fn;
    out.tangentialForce = Ft;
    out.rollingTorque = Mr;
    out.force = Fn*n + Ft;
    const vec3 nxFt = n.cross(Ft);
    out.torqueI = Mr - k.leverI*nxFt;
    out.torqueJ = -Mr - k.leverJ*nxFt;
    return out;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
