/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "duplicateEntries.H"
#include "dictionary.H"
#include "entry.H"
#include "IFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::slurry::input::refuseDuplicateEntries(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        return;     // the reader of the file reports it missing
    }
    dictionary dict;
    dict.name() = is.name();

    // dictionary::read keeps the global input mode (only the top-level
    // constructors reset it); an '#inputMode' in the file still applies
    entry::globalInputMode = entry::inputMode::ERROR;
    dict.read(is, false);
    entry::resetInputMode();
}


void Foam::slurry::input::refuseDuplicateEntriesInCase(const fileName& caseDir)
{
    for (const word sub : {"constant", "system"})
    {
        const fileName dir = caseDir/sub;
        fileNameList files = readDir(dir, fileName::FILE);
        Foam::sort(files);
        for (const fileName& f : files)
        {
            if (f.ext().empty() && f.name()[0] != '.')
            {
                refuseDuplicateEntries(dir/f);
            }
        }
    }
}

// ************************************************************************* //
