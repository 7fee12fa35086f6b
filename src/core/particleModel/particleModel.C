/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleModel.H"
#include "particleFields.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(particleModel, 0);
    defineRunTimeSelectionTable(particleModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleModel::particleModel
(
    particleSet& set,
    const dictionary& dict,
    const solverContext& context
)
:
    set_(set),
    dict_(dict),
    context_(context)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::dictionary& Foam::slurry::particleModel::coeffs() const
{
    return dict_.optionalSubDict(dict_.get<word>("model") + "Coeffs");
}


void Foam::slurry::particleModel::scaleMotion(const scalar f)
{
    const std::size_t n = set_.size();
    vec3* v = set_.velocity();
    for (std::size_t i = 0; i < n; ++i)
    {
        v[i] *= f;
    }
    if (set_.found(fields::angularVelocity))
    {
        vec3* w = set_.get(fields::angularVelocity).begin();
        for (std::size_t i = 0; i < n; ++i)
        {
            w[i] *= f;
        }
    }
}


// ************************************************************************* //
