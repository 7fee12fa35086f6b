/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::vtkWallWriter

Description
    Writes wall geometry (a list of polygons) as a VTK PolyData surface with
    OpenFOAM's vtk::surfaceWriter, so that walls show in ParaView beside
    the particles:  <case>/VTK/walls.vtp, with a per-face wall index.

SourceFiles
    vtkWallWriter.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_vtkWallWriter_H
#define slurry_vtkWallWriter_H

#include "pointField.H"
#include "faceList.H"
#include "labelList.H"
#include "fileName.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class vtkWallWriter Declaration
\*---------------------------------------------------------------------------*/

class vtkWallWriter
{
public:

    //- Write the surface; wallIndex gives each face's wall (cell data)
    static void write
    (
        const fileName& file,
        const pointField& points,
        const faceList& faces,
        const labelList& wallIndex,
        const scalar time
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
