/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "rheologyModel.H"
#include "inputChecks.H"
#include "lookupConstructor.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::slurry::rheologyModel> Foam::slurry::rheologyModel::New
(
    const dictionary& dict
)
{
    // Coefficients of models not selected may stay in the file
    input::checkEntries(dict, {"rheologyModel"}, true);

    const word modelType(dict.get<word>("rheologyModel", keyType::LITERAL));

    return autoPtr<rheologyModel>
    (
        lookupConstructor
        (
            dict, "rheologyModel", modelType, *dictionaryConstructorTablePtr_
        )(dict)
    );
}


// ************************************************************************* //
