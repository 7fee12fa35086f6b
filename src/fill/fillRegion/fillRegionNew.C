/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fillRegion.H"
#include "inputChecks.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::slurry::fillRegion> Foam::slurry::fillRegion::New
(
    const dictionary& dict,
    const fillDomain& domain
)
{
    // The region's type; an annulus's arrangement selects its leaf
    word modelType = input::readChoice(dict, "type", {"box", "annulus"});
    if
    (
        modelType == "annulus"
     && dict.found("arrangement")
     && input::readChoice
        (
            dict, "arrangement", {"lattice", "random"}
        ) == "random"
    )
    {
        modelType = "randomAnnulus";
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "fillRegion",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<fillRegion>(cstrIter()(dict, domain));
}


// ************************************************************************* //
