/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::wallMotion

Description
    Prescribed rigid motion of a wall: rotation about an axis through
    'origin' at angular velocity omega(t) and translation at velocity
    U(t), both OpenFOAM Function1 entries, so ramps and speed schedules
    are tables:
    \verbatim
        motion
        {
            origin      (0 0 0);
            axis        (0 0 1);
            omega       table ((0 0) (0.1 10) (1 10));   // [rad/s]
            velocity    constant (0 0 0);                // [m/s], optional
            integrationInterval 1e-4;                    // [s], optional
        }
    \endverbatim
    The rotation angle and the displacement are integrals of the
    Function1s over time, computed by Gauss-Legendre quadrature on fixed
    intervals of 'integrationInterval' (default 1e-4 s; exact for tables
    whose points fall on multiples of it), so positions do not drift with
    the time step and do not depend on the step history.
    (OpenFOAM v1912's Table::integrate fails outside the table and at its
    first point, hence the own quadrature.)  A wall without a motion entry
    is fixed.  Instead of omega, 'drive <name>;' turns the wall with a
    wallDrive that a controller sets while the run goes (the viscometer's
    speed schedule); its angle integral is exact.

SourceFiles
    wallMotion.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_wallMotion_H
#define slurry_wallMotion_H

#include "particleField.H"
#include "wallDrive.H"
#include "Function1.H"
#include "dictionary.H"

#include <Eigen/Geometry>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class wallMotion Declaration
\*---------------------------------------------------------------------------*/

class wallMotion
{
    // Private data

        bool moving_;
        vec3 origin_;
        vec3 axis_;
        autoPtr<Function1<scalar>> omega_;
        std::shared_ptr<wallDrive> drive_;
        autoPtr<Function1<vector>> velocity_;

        //- Length of the intervals of the angle/displacement quadrature
        scalar interval_;

        //- Cumulative integrals at multiples of interval_ (grown lazily)
        mutable std::vector<scalar> angleAt_;
        mutable std::vector<vec3> shiftAt_;


    // Private member functions

        //- Integrals of omega and velocity over [t0, t1] (3-point
        //  Gauss-Legendre: exact for polynomials of degree 5, so for the
        //  pieces of a table between its points)
        scalar integrateOmega(const scalar t0, const scalar t1) const;
        vec3 integrateVelocity(const scalar t0, const scalar t1) const;

        //- Rotation angle and displacement at t: cached sums over whole
        //  intervals plus the last partial one, a function of t alone (so
        //  restarts reproduce it bit for bit)
        void integrals(const scalar t, scalar& angle, vec3& shift) const;


public:

    //- Rigid transformation at one time: x = R (x0 - origin) + origin + s
    struct pose
    {
        Eigen::Matrix3d rotation;
        vec3 shift;
        vec3 origin;       //- moved origin (origin + s)
        vec3 omega;        //- angular velocity vector [rad/s]
        vec3 alpha;        //- angular acceleration vector [rad/s^2]
        vec3 velocity;     //- translation velocity [m/s]
        vec3 acceleration; //- translation acceleration [m/s^2]

        vec3 position(const vec3& x0, const vec3& origin0) const
        {
            return rotation*(x0 - origin0) + origin;
        }
        vec3 velocityAt(const vec3& x) const
        {
            return omega.cross(x - origin) + velocity;
        }
        vec3 accelerationAt(const vec3& x) const
        {
            const vec3 d = x - origin;
            return alpha.cross(d) + omega.cross(omega.cross(d)) + acceleration;
        }
    };


    // Constructors

        //- Fixed wall
        wallMotion();

        //- From the wall's dictionary (reads the optional 'motion')
        //- From the 'motion' sub-dictionary of wallDict (none: fixed).  A
        //  'drive' is found on the registry db, by default that of the
        //  case dictionary wallDict belongs to (sphProperties,
        //  demProperties: their Time)
        explicit wallMotion
        (
            const dictionary& wallDict,
            const objectRegistry* db = nullptr
        );


    // Member functions

        bool moving() const { return moving_; }
        const vec3& origin() const { return origin_; }
        const vec3& axis() const { return axis_; }

        //- The drive turning the wall (null if none)
        const std::shared_ptr<wallDrive>& drive() const { return drive_; }

        //- Angular speed about the axis at time t [rad/s]
        scalar omega(const scalar t) const;

        //- Pose at time t
        pose at(const scalar t) const;

        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
