/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "lookupConstructor.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::slurry::dragModel> Foam::slurry::dragModel::New
(
    const dictionary& dict
)
{
    if (!dict.found("dragModel", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'dragModel' in dictionary " << dict.name()
            << nl << "Valid drag models are: "
            << dictionaryConstructorTablePtr_->sortedToc() << nl
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("dragModel", keyType::LITERAL));

    return autoPtr<dragModel>
    (
        lookupConstructor
        (
            dict, "dragModel", modelType, *dictionaryConstructorTablePtr_
        )(dict)
    );
}


// ************************************************************************* //
