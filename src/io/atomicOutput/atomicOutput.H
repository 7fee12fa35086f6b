/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::atomicOutput

Description
    Output that is either complete or absent, whatever stops the run (a
    kill, a full disk, a crash): a file or a time directory is written
    under a hidden temporary name beside its final one and renamed into
    place when complete.  A rename within one directory is atomic on
    POSIX file systems, so a reader (a restart, ParaView) sees the old
    version or the new one, never a part.

    Temporary names start with '.' and end in '.writing'; OpenFOAM's time
    search and ParaView's series ignore them, and removeStale deletes the
    ones a killed run left behind.

SourceFiles
    atomicOutput.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_atomicOutput_H
#define slurry_atomicOutput_H

#include "fileNameList.H"

namespace Foam
{
namespace slurry
{
namespace atomicOutput
{

//- The temporary name of a file or directory: <parent>/.<name>.writing
fileName temporary(const fileName& target);

//- Rename the complete temporary file or directory onto target; an
//  existing target is replaced (a directory is moved aside first and
//  removed after).  Stops with a message if the rename fails.
void commit(const fileName& temporary, const fileName& target);

//- Remove the temporaries a killed run left in dir; returns their names
fileNameList removeStale(const fileName& dir);

} // End namespace atomicOutput
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
