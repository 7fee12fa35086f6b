/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vtkWallWriter.H"
#include "foamVtkSurfaceWriter.H"
#include "instant.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::vtkWallWriter::write
(
    const fileName& file,
    const pointField& points,
    const faceList& faces,
    const labelList& wallIndex,
    const scalar time
)
{
    vtk::surfaceWriter writer
    (
        points,
        faces,
        vtk::formatType::INLINE_BASE64,
        file,
        false
    );
    writer.setTime(instant(time));
    writer.beginFile("walls");
    writer.writeTimeValue();
    writer.writeGeometry();
    writer.beginCellData(1);
    writer.write("wall", wallIndex);
    writer.endCellData();
    writer.close();
}


// ************************************************************************* //
