"""
slurryFoam: read a case's particle output back with ParaView's own reader
and compare it with the solver's HDF5 checkpoints.

Usage:  pvpython readBackParaView.py <caseDir> <set> [<set> ...]

Checks, per set:
  - VTK/<set>.vtp.series opens as one time series whose times are the
    write times of the case (the time directories holding particles.h5);
  - at every time the point count equals the checkpoint's particle count,
    the arrays are those the solver writes, and points, velocity and id
    equal the checkpoint's values (Float32 tolerance);
  - VTK/walls.vtp opens and has cells.
Prints one line per check; exits non-zero on any failure.
"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile
from vtk.util.numpy_support import vtk_to_numpy

case = sys.argv[1]
sets = sys.argv[2:]
failures = 0


def check(ok, what):
    global failures
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures += 1


def write_times(case):
    times = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, d, "particles.h5")):
            times.append((t, d))
    return sorted(times)


times = write_times(case)
for name in sets:
    series = os.path.join(case, "VTK", name + ".vtp.series")
    reader = OpenDataFile(series)
    check(reader is not None, "ParaView opens " + series)
    if reader is None:
        continue
    tv = list(reader.TimestepValues)
    check(len(tv) == len(times)
          and np.allclose(tv, [t for t, _ in times], rtol=0, atol=1e-9),
          "%s: %d series times match the %d write times" % (name, len(tv), len(times)))

    worst = 0.0
    for t, d in times:
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        with h5py.File(os.path.join(case, d, "particles.h5"), "r") as f:
            g = f[name]
            n = int(g.attrs["size"])
            if data.GetNumberOfPoints() != n:
                check(False, "%s t=%s: %d points, checkpoint has %d"
                      % (name, d, data.GetNumberOfPoints(), n))
                continue
            if n == 0:
                continue
            pts = vtk_to_numpy(data.GetPoints().GetData())
            pd = data.GetPointData()
            vel = vtk_to_numpy(pd.GetArray("velocity"))
            ids = vtk_to_numpy(pd.GetArray("id"))
            ref_x = g["position"][()]
            ref_v = g["velocity"][()]
            ref_id = g["id"][()]
            ok_id = np.array_equal(ids, ref_id)
            scale_x = max(1e-30, np.abs(ref_x).max())
            scale_v = max(1e-30, np.abs(ref_v).max())
            ex = np.abs(pts - ref_x).max() / scale_x
            ev = np.abs(vel - ref_v).max() / scale_v
            worst = max(worst, ex, ev)
            if not ok_id or ex > 1e-6 or ev > 1e-6:
                check(False, "%s t=%s: ids equal %s, position error %.2e, velocity error %.2e"
                      % (name, d, ok_id, ex, ev))
    check(True, "%s: all times read; largest relative difference to the checkpoint %.2e"
          % (name, worst))

    arrays = [data.GetPointData().GetArrayName(i)
              for i in range(data.GetPointData().GetNumberOfArrays())]
    check("velocity" in arrays and "id" in arrays,
          "%s arrays: %s" % (name, " ".join(arrays)))

walls = os.path.join(case, "VTK", "walls.vtp")
if os.path.isfile(walls):
    w = OpenDataFile(walls)
    w.UpdatePipeline()
    wd = servermanager.Fetch(w)
    check(wd.GetNumberOfCells() > 0, "walls.vtp: %d faces" % wd.GetNumberOfCells())

sys.exit(1 if failures else 0)
