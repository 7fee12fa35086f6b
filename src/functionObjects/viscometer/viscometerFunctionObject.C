/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerFunctionObject.H"
#include "fatalErrorsStop.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace functionObjects
{
    defineTypeNameAndDebug(viscometer, 0);
    addToRunTimeSelectionTable(functionObject, viscometer, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::slurry::particleSystem& particlesOf
(
    const Foam::Time& runTime,
    const Foam::word& name
)
{
    const Foam::slurry::fatalErrorsStop stop;
    return Foam::slurry::particleSystem::lookup
    (
        runTime, "Function object " + name
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::functionObjects::viscometer::viscometer
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    functionObject(name),
    runTime_(runTime),
    system_(particlesOf(runTime, name))
{
    const fatalErrorsStop stop;

    const solverContext& context = system_.context();
    control_.reset(new viscometerControl(runTime, context.domain));
    control_->setSolids(context.coupling.solids, context.coupling.depth);
    control_->restoreState(system_.restoredState());
    control_->start(runTime.value(), runTime.timeIndex() == 0);
    control_->writeInfo(Info);
    system_.addStateHolder(*this);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::slurry::functionObjects::viscometer::~viscometer()
{
    system_.removeStateHolder(*this);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::slurry::functionObjects::viscometer::execute()
{
    control_->update
    (
        runTime_.value(),
        runTime_.deltaTValue(),
        system_.models(),
        system_.sets()
    );
    if (control_->finished())
    {
        // The schedule is done: the run writes this state and ends
        const_cast<Time&>(runTime_).setEndTime(runTime_.value());
    }
    return true;
}


void Foam::slurry::functionObjects::viscometer::saveState
(
    std::map<std::string, double>& s
) const
{
    control_->saveState(s);
}


// ************************************************************************* //
