/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "formulaDragModel.H"
#include "addToRunTimeSelectionTable.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Formula>
Foam::slurry::formulaDragModel<Formula>::formulaDragModel
(
    const dictionary& dict
)
:
    dragModel(),
    formula_(),
    isDefault_()
{
    readCoeffs
    (
        coeffsDict(dict, typeName, coeffKeys(Formula::entries)),
        Formula::entries,
        formula_,
        isDefault_
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Formula>
void Foam::slurry::formulaDragModel<Formula>::writeInfo(Ostream& os) const
{
    os  << "    dragModel       " << type()
        << " (" << description << ")" << nl;
    writeCoeffs(os, Formula::entries, formula_, isDefault_);
}


// ************************************************************************* //
