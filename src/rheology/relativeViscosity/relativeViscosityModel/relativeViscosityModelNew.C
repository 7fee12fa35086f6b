/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "relativeViscosityModel.H"
#include "lookupConstructor.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::slurry::relativeViscosityModel>
Foam::slurry::relativeViscosityModel::New(const dictionary& dict)
{
    const word modelType
    (
        dict.get<word>("relativeViscosity", keyType::LITERAL)
    );
    const auto cstr = lookupConstructor
    (
        dict, "relativeViscosity", modelType, *dictionaryConstructorTablePtr_
    );
    const dictionary coeffs =
        dict.subOrEmptyDict(modelType + "Coeffs", keyType::LITERAL);
    return cstr(coeffs);
}


// ************************************************************************* //
