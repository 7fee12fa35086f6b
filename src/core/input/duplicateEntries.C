/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "duplicateEntries.H"
#include "dictionary.H"
#include "entry.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "error.H"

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

    // Only a duplicate stops here: any other error of the file (a syntax
    // error, an include that a later tool writes) is the reader's to
    // report, with its context.  dictionary::read keeps the global input
    // mode (only the top-level constructors reset it); an '#inputMode'
    // in the file still applies.
    const bool throwingIO = FatalIOError.throwExceptions(true);
    const bool throwing = FatalError.throwExceptions(true);
    string duplicateIn;
    label line = -1;
    string what;
    try
    {
        strictInputMode strict;
        dict.read(is, false);
    }
    catch (const Foam::IOerror& e)
    {
        if (e.message().find("duplicate entry") != string::npos)
        {
            duplicateIn = e.ioFileName();
            line = e.ioStartLineNumber();
            what = e.message();
        }
    }
    catch (const Foam::error&)
    {}
    FatalError.throwExceptions(throwing);
    FatalIOError.throwExceptions(throwingIO);

    if (!duplicateIn.empty())
    {
        FatalErrorInFunction
            << "Dictionary file " << duplicateIn << ", line " << line << ": "
            << what.c_str() << nl
            << "A keyword may be given once per scope: OpenFOAM would merge"
            << " the two (two walls of one name become one).  Rename one,"
            << " or write '#overwrite <keyword> ...;' to replace an included"
            << " value on purpose." << nl << exit(FatalError);
    }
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
