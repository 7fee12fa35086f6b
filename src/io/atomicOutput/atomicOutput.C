/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "atomicOutput.H"
#include "OSspecific.H"
#include "error.H"

#include <cstdio>
#include <cerrno>
#include <cstring>
#include <dirent.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const char* const suffix = ".writing";

bool isTemporary(const std::string& s)
{
    const std::size_t n = std::strlen(suffix);
    return
        s.size() > n + 1 && s[0] == '.'
     && s.compare(s.size() - n, n, suffix) == 0;
}


[[noreturn]] void renameFailed
(
    const Foam::fileName& from,
    const Foam::fileName& to,
    const int err
)
{
    FatalErrorInFunction
        << "Cannot rename " << from << " to " << to << ": "
        << std::strerror(err) << Foam::nl
        << "The previous output is unchanged; free disk space or fix the"
        << " permissions and run again." << Foam::nl
        << Foam::exit(Foam::FatalError);
    std::abort();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::slurry::atomicOutput::temporary(const fileName& target)
{
    return target.path()/("." + target.name() + suffix);
}


void Foam::slurry::atomicOutput::commit
(
    const fileName& temporary,
    const fileName& target
)
{
    if (isDir(target) && isDir(temporary))
    {
        // rename(2) replaces only an empty directory: move the old one
        // aside, put the new one in place, then remove the old
        const fileName aside =
            target.path()/("." + target.name() + ".replaced" + suffix);
        rmDir(aside, true);
        if (std::rename(target.c_str(), aside.c_str()) != 0)
        {
            renameFailed(target, aside, errno);
        }
        if (std::rename(temporary.c_str(), target.c_str()) != 0)
        {
            renameFailed(temporary, target, errno);
        }
        rmDir(aside, true);
        return;
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0)
    {
        renameFailed(temporary, target, errno);
    }
}


Foam::fileNameList Foam::slurry::atomicOutput::removeStale(const fileName& dir)
{
    // OpenFOAM's readDir skips hidden names, which the temporaries are
    fileNameList stale;
    if (DIR* d = ::opendir(dir.c_str()))
    {
        while (const dirent* e = ::readdir(d))
        {
            if (isTemporary(e->d_name))
            {
                stale.append(e->d_name);
            }
        }
        ::closedir(d);
    }
    for (const fileName& f : stale)
    {
        if (isDir(dir/f))
        {
            rmDir(dir/f, true);
        }
        else
        {
            rm(dir/f);
        }
    }
    return stale;
}

// ************************************************************************* //
