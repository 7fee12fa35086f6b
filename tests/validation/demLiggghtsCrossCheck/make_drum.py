#!/usr/bin/python3
"""The scene of tests/validation/demLiggghtsCrossCheck: a closed drum and one initial packing.

    make_drum.py stl    out.stl                      the drum as an ASCII STL
    make_drum.py pack   SEED out.data                a random loose packing (LIGGGHTS data file)

The drum: a cylinder of radius R about the y axis (through the origin) from y = 0 to y = L, closed
by two flat end caps, cut into NT segments around and NY rings along (the side) and NT fan
triangles per cap; facet normals point into the drum (both codes treat the mesh as two-sided).
The same file is the LIGGGHTS mesh ('fix mesh/surface/stress') and our triSurface wall.

The packing: N spheres of diameter D placed by random sequential addition (seeded) without
overlap, at least GAP off the walls and each other, in the part of the drum below z = ZTOP; they
then fall and settle under gravity (-z) in each code.  Written as a LIGGGHTS data file
(atom_style granular: id type diameter density x y z; atom type 2 is the drum's material) that
the run script also feeds to our solver (demState.set_particles), so both codes start from
identical positions.
"""
import math
import random
import sys

R = 0.010           # drum radius [m]
L = 0.012           # drum length [m]
NT = 96             # segments around (chord 0.65 mm, sagitta 5 um)
NY = 12             # rings along the side
N = 1500            # spheres (about 35 % of the drum's volume once settled)
D = 1.0e-3          # diameter [m]
RHO = 2800.0        # density [kg/m^3]
GAP = 0.05*D        # clearance at the start [m]
ZTOP = 0.0075       # top of the region filled at the start [m]
BOX = 0.001         # margin of the simulation box around the drum [m]


def stl(path):
    tris = []
    ring = [(R*math.cos(2*math.pi*k/NT), R*math.sin(2*math.pi*k/NT)) for k in range(NT)]
    for j in range(NY):
        y0, y1 = L*j/NY, L*(j + 1)/NY
        for k in range(NT):
            (x0, z0), (x1, z1) = ring[k], ring[(k + 1) % NT]
            a, b, c, d = (x0, y0, z0), (x1, y0, z1), (x1, y1, z1), (x0, y1, z0)
            tris += [(a, c, b), (a, d, c)]
    for y, s in ((0.0, 1), (L, -1)):
        for k in range(NT):
            (x0, z0), (x1, z1) = ring[k], ring[(k + 1) % NT]
            t = ((0.0, y, 0.0), (x0, y, z0), (x1, y, z1))
            tris.append(t if s > 0 else (t[0], t[2], t[1]))
    with open(path, "w") as f:
        f.write("solid drum\n")
        for t in tris:
            u = [t[1][i] - t[0][i] for i in range(3)]
            v = [t[2][i] - t[0][i] for i in range(3)]
            n = [u[1]*v[2] - u[2]*v[1], u[2]*v[0] - u[0]*v[2], u[0]*v[1] - u[1]*v[0]]
            m = math.sqrt(sum(c*c for c in n))
            f.write(" facet normal %.9e %.9e %.9e\n  outer loop\n" % tuple(c/m for c in n))
            for p in t:
                f.write("   vertex %.9e %.9e %.9e\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid drum\n")
    sys.stderr.write("%s: %d triangles, R %.4g m, L %.4g m\n" % (path, len(tris), R, L))


def pack(seed, path):
    rng = random.Random(seed)
    # inscribed polygon: the flat facets are R cos(pi/NT) from the axis
    rIn = R*math.cos(math.pi/NT) - 0.5*D - GAP
    cell = D + GAP
    grid = {}
    pts = []
    tries = 0
    while len(pts) < N:
        tries += 1
        if tries > 1000000:
            sys.exit("make_drum.py: cannot place %d spheres below z = %g" % (N, ZTOP))
        x = rng.uniform(-rIn, rIn)
        z = rng.uniform(-rIn, min(rIn, ZTOP))
        y = rng.uniform(0.5*D + GAP, L - 0.5*D - GAP)
        if x*x + z*z > rIn*rIn:
            continue
        key = (int(math.floor(x/cell)), int(math.floor(y/cell)), int(math.floor(z/cell)))
        ok = True
        for i in (-1, 0, 1):
            for j in (-1, 0, 1):
                for k in (-1, 0, 1):
                    for (px, py, pz) in grid.get((key[0] + i, key[1] + j, key[2] + k), ()):
                        if (x - px)**2 + (y - py)**2 + (z - pz)**2 < cell*cell:
                            ok = False
        if ok:
            grid.setdefault(key, []).append((x, y, z))
            pts.append((x, y, z))
    with open(path, "w") as f:
        f.write("drum packing: %d spheres d = %g m, seed %d (make_drum.py)\n\n" % (N, D, seed))
        f.write("%d atoms\n2 atom types\n\n" % N)     # 2: the drum
        f.write("%.9e %.9e xlo xhi\n" % (-R - BOX, R + BOX))
        f.write("%.9e %.9e ylo yhi\n" % (-BOX, L + BOX))
        f.write("%.9e %.9e zlo zhi\n\nAtoms\n\n" % (-R - BOX, R + BOX))
        for n, (x, y, z) in enumerate(pts, 1):
            f.write("%d 1 %.6e %.3f %.9e %.9e %.9e\n" % (n, D, RHO, x, y, z))
    sys.stderr.write("%s: %d spheres, seed %d, %d tries\n" % (path, N, seed, tries))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "stl":
        stl(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "pack":
        pack(int(sys.argv[2]), sys.argv[3])
    else:
        sys.exit(__doc__)
