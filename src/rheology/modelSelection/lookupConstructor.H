/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The look-up of a model's constructor in its run-time selection table,
    shared by the selectors of the rheology and drag models: an unknown
    model type stops with the dictionary, the keyword that named it and
    the list of valid types.

SourceFiles
    lookupConstructor.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_lookupConstructor_H
#define slurry_lookupConstructor_H

#include "dictionary.H"
#include "error.H"

namespace Foam
{
namespace slurry
{

// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- The constructor of modelType in table (a run-time selection table);
//  stops naming dict and keyword, listing the valid types, if absent
template<class Table>
inline typename Table::mapped_type lookupConstructor
(
    const dictionary& dict,
    const word& keyword,
    const word& modelType,
    const Table& table
)
{
    auto cstrIter = table.cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, keyword, modelType, table)
            << exit(FatalIOError);
    }

    return cstrIter();
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
