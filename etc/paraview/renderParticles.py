"""
slurryFoam: render the last time of a particle series to a PNG with
ParaView (pvbatch under xvfb-run), the walls shown as a wireframe.

Usage:  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
            pvbatch renderParticles.py VTK/<set>.vtp.series out.png [array]
"""
import os
import sys

from paraview.simple import (ColorBy, Delete, GetActiveViewOrCreate,
                             GetColorTransferFunction, OpenDataFile,
                             ResetCamera, SaveScreenshot, Show)

series = sys.argv[1]
png = sys.argv[2]
array = sys.argv[3] if len(sys.argv) > 3 else "velocity"

reader = OpenDataFile(series)
t = reader.TimestepValues[-1] if reader.TimestepValues else 0.0
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 800]
view.ViewTime = t
disp = Show(reader, view)
disp.SetRepresentationType("Points")
disp.PointSize = 4
ColorBy(disp, ("POINTS", array, "Magnitude"))
disp.RescaleTransferFunctionToDataRange(True)
disp.SetScalarBarVisibility(view, True)

walls = os.path.join(os.path.dirname(series), "walls.vtp")
if os.path.isfile(walls):
    w = Show(OpenDataFile(walls), view)
    w.SetRepresentationType("Wireframe")

view.CameraPosition = [1, 0.6, 1.4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
ResetCamera(view)
SaveScreenshot(png, view, ImageResolution=[1000, 800])
Delete(view)
print("written", png, "at t =", t)
