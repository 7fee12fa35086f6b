/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::input

Description
    A keyword given twice in one dictionary of a case is an error.

    OpenFOAM merges a repeated keyword into the first (sub-dictionaries
    merged entry by entry, values replaced), so two walls both called
    'bob' in constant/demProperties silently become one wall.  slurryFoam
    reads every dictionary file of constant/ and system/ once more in
    OpenFOAM's 'error' input mode, which stops at the second occurrence
    with the file, the line and the keyword.  An intended override of an
    included value is written '#overwrite key value;' (or the file starts
    with '#inputMode merge').

SourceFiles
    duplicateEntries.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_duplicateEntries_H
#define slurry_duplicateEntries_H

#include "fileName.H"
#include "entry.H"

namespace Foam
{
namespace slurry
{
namespace input
{

//- While in scope, a dictionary read from a stream stops at a keyword
//  given twice (OpenFOAM's 'error' input mode); for the dictionaries
//  inside lists, which the file's check cannot see
class strictInputMode
{
public:
    strictInputMode() { entry::globalInputMode = entry::inputMode::ERROR; }
    ~strictInputMode() { entry::resetInputMode(); }
    strictInputMode(const strictInputMode&) = delete;
    void operator=(const strictInputMode&) = delete;
};


//- Stop at the first keyword that the dictionary file repeats in one scope
void refuseDuplicateEntries(const fileName& file);

//- The same for every dictionary file (a regular file without an
//  extension) in <caseDir>/constant and <caseDir>/system
void refuseDuplicateEntriesInCase(const fileName& caseDir);

} // End namespace input
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
