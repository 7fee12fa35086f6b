"""Helpers of the DEM regression checks (no check of their own).

set_particles(file, name, x, v, radius=None, material=None, omega=None)
    Replace the particles of set 'name' in a start state <case>/0/particles.h5
    written by fillParticles (which provides the file's format attributes):
    positions x and velocities v (N x 3), optional radius (N), material
    index (N, int64) and angular velocity (N x 3).  Ids are 0 .. N-1.

read_set(file, name)
    The fields of a set of a checkpoint as numpy arrays, sorted by id.

columns(datFile)
    The columns of a postProcessing .dat file by name (header '# Time ...').
"""
import h5py
import numpy as np

RESTART = 3      # output | restart flags of the checkpoint format


def set_particles(path, name, x, v, radius=None, material=None, omega=None):
    x = np.asarray(x, dtype=float).reshape(-1, 3)
    v = np.asarray(v, dtype=float).reshape(-1, 3)
    n = len(x)
    with h5py.File(path, "r+") as f:
        if name in f:
            del f[name]
        g = f.create_group(name)
        g.attrs["size"] = np.int64(n)

        def put(key, data, dtype):
            d = g.create_dataset(key, data=np.asarray(data, dtype=dtype))
            d.attrs["flags"] = np.int64(RESTART)

        put("position", x, float)
        put("velocity", v, float)
        put("id", np.arange(n), np.int64)
        if radius is not None:
            put("radius", np.broadcast_to(radius, (n,)), float)
        if material is not None:
            put("material", np.broadcast_to(material, (n,)), np.int64)
        if omega is not None:
            put("angularVelocity", np.asarray(omega, dtype=float).reshape(-1, 3), float)


def read_set(path, name):
    with h5py.File(path, "r") as f:
        g = f[name]
        order = np.argsort(g["id"][()])
        return {k: g[k][()][order] for k in g.keys()}


def columns(path):
    header = None
    with open(path) as f:
        for line in f:
            if line.startswith("# Time"):
                header = line[1:].split()
    data = np.loadtxt(path, ndmin=2)
    return {h: data[:, i] for i, h in enumerate(header)}
