/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::vtkParticleWriter

Description
    Writes one particle set as a VTK PolyData file (.vtp) per write time,
    with every field of the set that carries the output flag, in appended
    raw binary, and keeps the time series file <set>.vtp.series that
    ParaView opens as one data set over time with the solver's times.

    Files: <case>/VTK/<set>_<timeIndex>.vtp and <case>/VTK/<set>.vtp.series

    The encoding is OpenFOAM's own (vtk::formatter from libfileFormats, the
    machinery of the vtkCloud function object), used in two passes as the
    appended layout needs: the XML part declares every array with its
    offset, then the AppendedData section holds the arrays in that order.
    Floating-point arrays are Float32 (the formatter writes doubles as
    floats) and integer arrays Int32 (OpenFOAM's label); the HDF5
    checkpoint, not the VTK file, carries the full double precision.

    The series is rebuilt from the .vtp files present, not read back: on
    a restart it lists every file of the set with a step index below the
    start step (times from each file's header), so a series file lost or
    emptied by a killed run is recovered and a stale future is never
    shown.  Every .vtp file and every new version of the series is
    written under a temporary name and renamed into place (atomicOutput),
    so a kill leaves the previous complete version.

SourceFiles
    vtkParticleWriter.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_vtkParticleWriter_H
#define slurry_vtkParticleWriter_H

#include "particleSet.H"
#include "fileName.H"
#include "foamVtkSeriesWriter.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                      Class vtkParticleWriter Declaration
\*---------------------------------------------------------------------------*/

class vtkParticleWriter
{
    // Private data

        //- The VTK/ folder of the case
        fileName dir_;

        //- Name of the particle set
        word setName_;

        //- Time series of the written files
        vtk::seriesWriter series_;


public:

    // Constructors

        //- Writer for set setName in caseDir/VTK, whose series starts with
        //  the files <setName>_<index>.vtp present with index < startIndex
        vtkParticleWriter
        (
            const fileName& caseDir,
            const word& setName,
            const label startIndex
        );


    // Member functions

        //- Path of the series file
        fileName seriesFile() const;

        //- The time in the header comment of a .vtp file written by
        //  write() (false if the file has none)
        static bool readTime(const fileName& file, scalar& time);

        //- Write the set at a time; returns the .vtp file written
        fileName write
        (
            const particleSet& set,
            const scalar time,
            const label timeIndex
        );

        //- Write one .vtp file (no series bookkeeping)
        static void writeFile
        (
            const fileName& file,
            const particleSet& set,
            const scalar time,
            const std::string& comment
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
