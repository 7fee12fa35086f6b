/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowScale.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(flowScale, 0);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::flowScale::flowScale(const objectRegistry& db)
:
    regIOobject
    (
        IOobject
        (
            "flowScale",
            db.time().constant(),
            db,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::flowScale::set(const objectRegistry& db, const value& v)
{
    if (!db.foundObject<flowScale>("flowScale"))
    {
        // (the registry owns it)
        const_cast<objectRegistry&>(db).store(new flowScale(db));
    }
    const_cast<flowScale&>(db.lookupObject<flowScale>("flowScale")).value_ = v;
}


Foam::slurry::flowScale::value Foam::slurry::flowScale::of
(
    const objectRegistry& db
)
{
    const flowScale* s = db.findObject<flowScale>("flowScale");
    return s ? s->value_ : value();
}


// ************************************************************************* //
