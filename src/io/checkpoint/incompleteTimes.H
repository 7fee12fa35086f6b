/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::incompleteTimes

Description
    A restart ('startFrom latestTime') from the newest complete state.

    A time directory is complete when it holds its checkpoint
    (particles.h5): slurryFoam writes a time directory under a temporary
    name and renames it when complete, so only a directory left by an
    older build, a copy or a hand edit can lack it.  Before OpenFOAM's
    Time picks the latest time, setAside renames every time directory
    newer than the newest complete one to .<time>.incomplete (kept, not
    deleted) with a warning naming it, and removes the temporaries of a
    killed run's last write (atomicOutput).

SourceFiles
    incompleteTimes.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_incompleteTimes_H
#define slurry_incompleteTimes_H

#include "fileName.H"
#include "label.H"

namespace Foam
{
namespace slurry
{
namespace incompleteTimes
{

//- For a case that starts from its latest time (system/controlDict):
//  rename the time directories newer than the newest one with a
//  checkpoint to hidden names, and remove stale temporaries.  Returns
//  the number of directories set aside.
label setAside(const fileName& caseDir);

} // End namespace incompleteTimes
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
