/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::hdf5Checkpoint

Description
    The complete state of a run in one HDF5 file per write time,
    <case>/<time>/particles.h5, from which a restart continues bit for bit.

    Layout
    \verbatim
        /                      attributes: format, version, time (double,
                               exact), timeIndex, deltaT, deltaT0
        /state                 attributes: named scalars of the models
                               (step counters, schedule stages, ...)
        /<set>                 attribute: size
        /<set>/<field>         dataset: double [N] or [N][3], int64 [N]
        /<set>/<field>@flags   (attribute 'flags' on each dataset)
    \endverbatim
    Every field with the restart flag is written, full double precision.
    Datasets are chunked with a Fletcher-32 checksum per chunk, and the
    metadata is in HDF5's 1.8 object format, whose headers carry
    checksums: a flipped bit anywhere is found on reading (format version
    2; version 1 files, without checksums, are still read).

    Writing goes to a temporary file that is renamed at the end, so a
    crash while writing never leaves a half-written checkpoint behind.
    Reading a missing, corrupt or truncated file, or one whose layout does
    not match, stops with a message naming the file and what is wrong.

SourceFiles
    hdf5Checkpoint.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_hdf5Checkpoint_H
#define slurry_hdf5Checkpoint_H

#include "particleSet.H"
#include "fileName.H"

#include <map>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class hdf5Checkpoint Declaration
\*---------------------------------------------------------------------------*/

class hdf5Checkpoint
{
public:

    //- Name of the checkpoint file inside a time directory
    static const char* const fileName_;

    //- Run state stored beside the particle fields
    struct runState
    {
        double time = 0;
        std::int64_t timeIndex = 0;
        double deltaT = 0;
        double deltaT0 = 0;

        //- Named scalars of the models (restored on restart)
        std::map<std::string, double> values;
    };

    //- What read() found for one set
    struct setReport
    {
        //- Fields of the set that the file did not hold (left at their
        //  initial values)
        std::vector<std::string> missing;

        //- An optional set absent from the file
        bool absent = false;
    };


    // Static member functions

        //- Write all sets (restart fields only) and the run state
        static void write
        (
            const fileName& file,
            const std::vector<const particleSet*>& sets,
            const runState& state
        );

        //- Read the run state and fill the sets found by name.  Fields in
        //  the file that a set lacks are registered; fields a set has that
        //  the file lacks are reported.  A set flagged optional that the
        //  file lacks is emptied (reported as missing entirely).  Fatal
        //  error on any I/O problem.
        static runState read
        (
            const fileName& file,
            const std::vector<particleSet*>& sets,
            std::vector<setReport>& reports,
            const std::vector<bool>& optional = std::vector<bool>()
        );

        //- Names of the sets stored in a file
        static std::vector<std::string> setNames(const fileName& file);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
