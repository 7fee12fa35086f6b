/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::input

Description
    Refusing, before anything is allocated, an input whose size the machine
    cannot hold: a particle spacing of 1e-8 m in a 10 cm box asks for 1e21
    particles, which would otherwise abort in 'new' with no entry named.

    The caller estimates the count of items (particles, cells, lattice
    sites) that an entry implies and the bytes each needs; checkSize
    stops with the entry, the count, the memory it needs and the memory
    the machine has available (MemAvailable of /proc/meminfo, else the
    physical memory), or when the count exceeds what an index can hold.
    The estimate is a lower bound (the fields alone, not the neighbour
    lists), so a size that is refused could never have run.

SourceFiles
    sizeGuard.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sizeGuard_H
#define slurry_sizeGuard_H

#include "dictionary.H"

namespace Foam
{
namespace slurry
{
namespace input
{

//- A lower bound of the memory one particle takes in a run: position,
//  velocity, id, mass and volume (88 bytes) and a model's fields, not
//  counting neighbour lists
constexpr double bytesPerParticle = 200;

//- Bytes of memory available to a new process (0 when unknown)
double availableMemory();

//- Stop, naming the entry key of dict, when count items of bytesEach
//  bytes exceed the available memory or count exceeds maxCount; what
//  names the items, e.g. "liquid particles"
void checkSize
(
    const dictionary& dict,
    const word& key,
    const double count,
    const double bytesEach,
    const char* what,
    const double maxCount = 2.0e9
);

//- Why count items of bytesEach cannot be held ("gives about N <what>,
//  needing ..."), or empty if they can
std::string sizeProblem
(
    const double count,
    const double bytesEach,
    const char* what,
    const double maxCount = 2.0e9
);

} // End namespace input
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
