/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleSystem.H"
#include "Time.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(particleSystem, 0);
}
}

const Foam::word Foam::slurry::particleSystem::registeredName
(
    "particleSystem"
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleSystem::particleSystem
(
    const solverContext& context,
    const PtrList<particleModel>& models
)
:
    regIOobject
    (
        IOobject
        (
            registeredName,
            context.runTime.timeName(),
            context.runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    ),
    context_(context),
    models_(models)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

const Foam::slurry::particleSystem& Foam::slurry::particleSystem::lookup
(
    const objectRegistry& runTime,
    const word& caller
)
{
    if (!runTime.foundObject<particleSystem>(registeredName))
    {
        FatalErrorInFunction
            << caller << " measures the particles of a run of sphDemFoam,"
            << " but no particle system is registered on " << runTime.name()
            << ": it can only run inside sphDemFoam" << nl
            << exit(FatalError);
    }
    return runTime.lookupObject<particleSystem>(registeredName);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleSystem::addStateHolder
(
    const runStateHolder& h
) const
{
    holders_.push_back(&h);
}


void Foam::slurry::particleSystem::removeStateHolder
(
    const runStateHolder& h
) const
{
    holders_.erase
    (
        std::remove(holders_.begin(), holders_.end(), &h),
        holders_.end()
    );
}


void Foam::slurry::particleSystem::saveState
(
    std::map<std::string, double>& state
) const
{
    for (const runStateHolder* h : holders_)
    {
        h->saveState(state);
    }
}


// ************************************************************************* //
