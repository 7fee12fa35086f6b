/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sizeGuard.H"
#include "error.H"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <sys/resource.h>
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A byte count as text with its unit (kB ... TB)
std::string bytesText(const double b)
{
    const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    double v = b;
    int u = 0;
    while (v >= 1000 && u < 5)
    {
        v /= 1000;
        ++u;
    }
    std::ostringstream os;
    os.precision(3);
    os << v << ' ' << unit[u];
    return os.str();
}


} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

double Foam::slurry::input::availableMemory()
{
    double available = 0;
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kB = 0;
    std::string unit;
    while (meminfo >> key >> kB >> unit)
    {
        if (key == "MemAvailable:")
        {
            available = 1024*kB;
            break;
        }
    }
    if (!(available > 0))
    {
        const long pages = sysconf(_SC_PHYS_PAGES);
        const long pageSize = sysconf(_SC_PAGE_SIZE);
        available =
            (pages > 0 && pageSize > 0) ? double(pages)*double(pageSize) : 0;
    }

    // A limit on the process's address space (ulimit -v) caps it too
    rlimit limit;
    if
    (
        getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY
    )
    {
        const double cap = double(limit.rlim_cur);
        available = (available > 0) ? std::min(available, cap) : cap;
    }
    return available;
}


std::string Foam::slurry::input::sizeProblem
(
    const double count,
    const double bytesEach,
    const char* what,
    const double maxCount
)
{
    std::ostringstream os;
    os.precision(3);
    if (!std::isfinite(count) || count > maxCount)
    {
        os << "gives about " << count << " " << what << ", more than the "
           << maxCount << " an index of this build can hold";
        return os.str();
    }
    const double need = count*bytesEach;
    const double have = availableMemory();
    if (have > 0 && need > have)
    {
        os << "gives about " << count << " " << what << ", needing at least "
           << bytesText(need) << ", more than the " << bytesText(have)
           << " of memory this machine has available";
        return os.str();
    }
    return std::string();
}


void Foam::slurry::input::checkSize
(
    const dictionary& dict,
    const word& key,
    const double count,
    const double bytesEach,
    const char* what,
    const double maxCount
)
{
    const std::string why = sizeProblem(count, bytesEach, what, maxCount);
    if (!why.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " " << why.c_str() << "." << nl
            << "Choose a value that gives fewer " << what << "."
            << nl << exit(FatalIOError);
    }
}


// ************************************************************************* //
