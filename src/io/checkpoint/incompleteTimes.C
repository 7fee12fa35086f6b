/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "incompleteTimes.H"
#include "hdf5Checkpoint.H"
#include "atomicOutput.H"
#include "TimePaths.H"
#include "IFstream.H"
#include "dictionary.H"
#include "OSspecific.H"
#include "error.H"

#include <cstdio>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A directory holding nothing but OpenFOAM's function-object state
//  (uniform/functionObjects), which the function objects write into the
//  time directory in the instant before the solver moves it aside
bool onlyFunctionObjectState(const Foam::fileName& dir)
{
    using namespace Foam;
    const auto onlySubDirectory = [](const fileName& d, const word& sub)
    {
        const fileNameList dirs = readDir(d, fileName::DIRECTORY);
        return
            readDir(d, fileName::FILE).empty()
         && dirs.size() == 1 && dirs[0] == sub;
    };
    return
        onlySubDirectory(dir, "uniform")
     && onlySubDirectory(dir/"uniform", "functionObjects");
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::label Foam::slurry::incompleteTimes::setAside(const fileName& caseDir)
{
    for (const fileName& f : atomicOutput::removeStale(caseDir))
    {
        Info<< "Removed " << caseDir/f << ", an incomplete write of a"
            << " stopped run" << nl;
    }

    IFstream is(caseDir/"system"/"controlDict");
    if (!is.good())
    {
        return 0;   // Time reports the missing controlDict
    }
    const dictionary controlDict(is);
    if (controlDict.getOrDefault<word>("startFrom", "") != "latestTime")
    {
        return 0;
    }

    const instantList times = TimePaths::findTimes(caseDir, "constant");
    label nSetAside = 0;
    for (label i = times.size() - 1; i >= 0; --i)
    {
        const word& name = times[i].name();
        if (name == "constant" || isFile(caseDir/name/hdf5Checkpoint::fileName_))
        {
            break;
        }
        const fileName from = caseDir/name;
        if (onlyFunctionObjectState(from))
        {
            // Nothing of the run's state: the write of that time redoes it
            rmDir(from, true);
            Info<< "Removed " << from << ", which held only the function"
                << " objects' state of a write that did not complete" << nl;
            continue;
        }
        fileName to = caseDir/("." + name + ".incomplete");
        for (label k = 1; exists(to, false); ++k)
        {
            to = caseDir/("." + name + ".incomplete" + Foam::name(k));
        }
        if (std::rename(from.c_str(), to.c_str()) != 0)
        {
            FatalErrorInFunction
                << "The time directory " << from << " holds no "
                << hdf5Checkpoint::fileName_ << " (an incomplete write) and"
                << " cannot be renamed out of the way; remove it and run"
                << " again" << nl << exit(FatalError);
        }
        WarningInFunction
            << "startFrom latestTime: the time directory " << from
            << " holds no " << hdf5Checkpoint::fileName_ << " (a write that"
            << " did not complete); renamed to " << to.name()
            << ", the run starts from the newest complete time" << nl << endl;
        ++nSetAside;
    }
    return nSetAside;
}

// ************************************************************************* //
