/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::flowScale

Description
    The velocity and length scales of the flow a run drives now, and the
    Mach number its weakly compressible liquid is to keep, on the run's
    registry (the object 'flowScale' on Time): set by what drives the flow
    (the viscometer's schedule, at each speed), read by the models whose
    numerics follow it (the SPH liquid's speed of sound), and by the solver
    for a warm start (the motion of every set scaled to a new velocity).
    Unset (velocity 0): the models keep their own settings.

SourceFiles
    flowScale.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_flowScale_H
#define slurry_flowScale_H

#include "regIOobject.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                          Class flowScale Declaration
\*---------------------------------------------------------------------------*/

class flowScale
:
    public regIOobject
{
public:

    //- The scales
    struct value
    {
        //- Velocity of the driven wall [m/s] (0: unset)
        scalar velocity = 0;

        //- Length across the flow, e.g. a gap [m]
        scalar length = 0;

        //- Mach number to keep, velocity/c0
        scalar mach = 0;

        //- Warm start: at a change of velocity the solver scales the
        //  motion of every set by the ratio of the new velocity to the
        //  last (sphDemSolver)
        bool rescale = false;

        bool isSet() const { return velocity > 0; }

        bool operator==(const value& o) const
        {
            return
                velocity == o.velocity && length == o.length
             && mach == o.mach && rescale == o.rescale;
        }

        bool operator!=(const value& o) const { return !(*this == o); }
    };


private:

    value value_;


public:

    TypeName("flowScale");


    // Constructors

        explicit flowScale(const objectRegistry& db);


    // Member functions

        //- Set the scales of the run of db
        static void set(const objectRegistry& db, const value& v);

        //- The scales of the run of db (unset if none were set)
        static value of(const objectRegistry& db);

        bool writeData(Ostream&) const override { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
