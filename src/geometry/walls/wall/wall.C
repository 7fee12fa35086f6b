/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wall.H"
#include "inputChecks.H"

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(wall, 0);
    defineRunTimeSelectionTable(wall, dictionary);
}
}

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

int Foam::slurry::wall::coordinateAxis(const vec3& v)
{
    const vec3 u = v.normalized();
    for (int a = 0; a < 3; ++a)
    {
        if (std::abs(std::abs(u[a]) - 1) < 1e-12)
        {
            return a;
        }
    }
    return -1;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::wall::wall
(
    const word& name,
    const dictionary& dict,
    const domainBox& domain
)
:
    name_(name),
    motion_(dict),
    domain_(domain)
{}


Foam::autoPtr<Foam::slurry::wall> Foam::slurry::wall::New
(
    const word& name,
    const dictionary& dict,
    const domainBox& domain
)
{
    const word wallType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(wallType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "wall",
            wallType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<wall>(cstrIter()(name, dict, domain));
}


// ************************************************************************* //
