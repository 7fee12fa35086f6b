/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::wallDrive

Description
    An angular speed omega(t) [rad/s] set while the run goes: a controller
    (the viscometer's speed schedule) ramps it from speed to speed when it
    decides to, and every wall whose motion names the drive turns with it:
    \verbatim
        motion
        {
            origin  (0 0 0);
            axis    (0 0 1);
            drive   bob;        // instead of omega
        }
    \endverbatim
    omega(t) is piecewise linear through knots (t_k, omega_k), starting
    at (0, 0) and constant after the last knot, so its integral (the
    rotation angle) is exact.  A ramp only adds knots at or after the
    time it is set, so the past of omega(t) never changes; the knots are
    part of the run's state (saveState/restoreState), so a restart turns
    the walls exactly as the first run did.

    Drives are registered on the run's object registry (its Time), in the
    table 'wallDrives': the controller and the walls of a run find the same
    drive by its name, and two runs in one process have drives of their
    own.

SourceFiles
    wallDrive.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_wallDrive_H
#define slurry_wallDrive_H

#include "word.H"
#include "scalar.H"
#include "objectRegistry.H"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                          Class wallDrive Declaration
\*---------------------------------------------------------------------------*/

class wallDrive
{
    // Private data

        //- Knots (t, omega), times strictly increasing
        std::vector<std::pair<double, double>> knots_;


public:

    // Constructors

        //- At rest: the single knot (0, 0)
        wallDrive();

        //- The drive of this name on the registry db (created at first
        //  use)
        static std::shared_ptr<wallDrive> named
        (
            const objectRegistry& db,
            const word& name
        );


    // Member functions

        //- Angular speed at time t [rad/s]
        scalar omega(const scalar t) const;

        //- Angular acceleration at time t [rad/s^2] (right derivative)
        scalar alpha(const scalar t) const;

        //- Integral of omega over [t0, t1] [rad], exact
        scalar integral(const scalar t0, const scalar t1) const;

        //- From time t0 on, ramp linearly from omega(t0) to omega1 over
        //  rampTime (>= 0), then hold; drops knots after t0
        void rampTo(const scalar t0, const scalar omega1, const scalar rampTime);

        const std::vector<std::pair<double, double>>& knots() const
        {
            return knots_;
        }

        //- Save/restore the knots as named scalars '<prefix>.knotI.t/omega'
        void saveState
        (
            const std::string& prefix,
            std::map<std::string, double>& s
        ) const;
        void restoreState
        (
            const std::string& prefix,
            const std::map<std::string, double>& s
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
