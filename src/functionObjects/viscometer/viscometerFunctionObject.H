/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::functionObjects::viscometer

Description
    The virtual coaxial-cylinder viscometer as a function object of
    sphDemFoam: runs the speed schedule of constant/viscometerProperties
    (viscometerControl: ramps the bob from speed to speed, records each
    steady torque, ends the run after the last speed) on the particles of
    the run, found on the run's registry (particleSystem).

    Errors in constant/viscometerProperties stop the run with the file and
    entry, as errors anywhere else do (OpenFOAM's function-object list
    would otherwise turn some of them into a warning and drop the object).

Usage
    system/controlDict:
    \verbatim
        functions
        {
            viscometer
            {
                type    viscometer;
                libs    ("libslurryFunctionObjects.so");
            }
        }
    \endverbatim
    The entries of constant/viscometerProperties: viscometerControl.H.

SourceFiles
    viscometerFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometerFunctionObject_H
#define slurry_viscometerFunctionObject_H

#include "viscometerControl.H"
#include "particleSystem.H"
#include "functionObject.H"

#include <memory>

namespace Foam
{
namespace slurry
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                          Class viscometer Declaration
\*---------------------------------------------------------------------------*/

class viscometer
:
    public functionObject,
    public runStateHolder
{
    // Private data

        const Time& runTime_;

        const particleSystem& system_;

        std::unique_ptr<viscometerControl> control_;


public:

    //- Runtime type information
    TypeName("viscometer");


    // Constructors

        viscometer
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor: no longer asked for its state
    virtual ~viscometer();


    // Member functions

        //- The schedule (speeds recorded so far, ...)
        const viscometerControl& control() const { return *control_; }

        //- Sample the step just taken; after the last speed tell the run
        //  to end at this time (it writes there)
        virtual bool execute();

        //- Everything is written as it is measured
        virtual bool write() { return true; }

        virtual void saveState(std::map<std::string, double>& s) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
