/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The run controls of system/controlDict that OpenFOAM's Time accepts
    without a word but that would make a run hang (deltaT 0 or negative),
    do nothing (deltaT longer than the run, endTime not after the start)
    or write nothing readable (writeInterval <= 0, writePrecision < 1):
    each stops before any work with the entry and what it must be.

\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"
#include "inputChecks.H"

#include <cmath>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

[[noreturn]] void badControl
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::string& value,
    const Foam::string& expected
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in " << dict.name() << " is " << value
        << ": " << expected.c_str() << Foam::nl << Foam::exit(Foam::FatalIOError);
    std::abort();
}


//- A required number entry (OpenFOAM's reader names a missing or
//  non-numeric one)
Foam::scalar number(const Foam::dictionary& dict, const Foam::word& key)
{
    return dict.get<Foam::scalar>(key);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::checkRunControls() const
{
    const dictionary& cd = runTime_.controlDict();

    const scalar dt = number(cd, "deltaT");
    if (!(dt > 0) || !std::isfinite(dt))
    {
        badControl(cd, "deltaT", Foam::name(dt), "the time step must be > 0");
    }

    const scalar start = runTime_.value();
    const scalar end = runTime_.endTime().value();
    const word stopAt = cd.getOrDefault<word>("stopAt", "endTime");
    // A restart of a run that has reached its endTime (a kill after its
    // last write) takes no step: it completes the output and ends
    const bool finished =
        cd.getOrDefault<word>("startFrom", "") == "latestTime"
     && runTime_.timeIndex() > 0
     && mag(end - start) < 0.5*dt;
    if (finished)
    {
        Info<< "The run is at its endTime " << end << ": nothing to step"
            << " (raise endTime to continue it)" << nl;
    }
    if (stopAt == "endTime" && !finished)
    {
        if (!std::isfinite(end) || !(end > start))
        {
            badControl
            (
                cd, "endTime", Foam::name(end),
                "the run starts at t = " + Foam::name(start)
              + " (startTime, or the latest time with startFrom latestTime)"
                " and must end after it: raise endTime to continue a run"
            );
        }
        // (Time runs while t < endTime - deltaT/2)
        if (!adjustTimeStep_ && end - start < 0.5*dt)
        {
            badControl
            (
                cd, "deltaT", Foam::name(dt),
                "the time step is more than twice the whole run (endTime -"
                " start = " + Foam::name(end - start) + "), which would take"
                " no step"
            );
        }
    }

    const std::vector<std::pair<word, wordList>> choices =
    {
        {"startFrom", {"firstTime", "startTime", "latestTime"}},
        {"stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}},
        {
            "writeControl",
            {"timeStep", "runTime", "adjustableRunTime", "clockTime", "cpuTime"}
        },
        {"writeFormat", {"ascii", "binary"}},
        {"writeCompression", {"on", "off", "yes", "no", "true", "false"}},
        {"timeFormat", {"general", "fixed", "scientific"}}
    };
    for (const auto& c : choices)
    {
        if (cd.found(c.first))
        {
            input::readChoice(cd, c.first, c.second);
        }
    }
    const word writeControl = cd.get<word>("writeControl");
    if (writeControl == "timeStep")
    {
        const scalar w = number(cd, "writeInterval");
        if (!(w >= 1) || w != std::floor(w))
        {
            badControl
            (
                cd, "writeInterval", Foam::name(w),
                "with 'writeControl timeStep' it counts steps: an integer"
                " >= 1"
            );
        }
    }
    else
    {
        const scalar w = number(cd, "writeInterval");
        if (!(w > 0) || !std::isfinite(w))
        {
            badControl
            (
                cd, "writeInterval", Foam::name(w),
                "the interval between writes must be > 0"
            );
        }
    }

    for (const word key : {"writePrecision", "timePrecision"})
    {
        if (cd.found(key))
        {
            const scalar p = number(cd, key);
            if (!(p >= 1 && p <= 30) || p != std::floor(p))
            {
                badControl
                (
                    cd, key, Foam::name(p),
                    "the number of significant digits must be an integer"
                    " in [1, 30]"
                );
            }
        }
    }
}

// ************************************************************************* //
