#!/usr/bin/python3
"""Creeping Newtonian flow in a cup and bob with a flat-ended bob: the
reference torque of the cupAndBob3D scene, independent of SPH.

At low Reynolds number the azimuthal flow of a Newtonian liquid between a
turning bob and a fixed cup is axisymmetric and decoupled from the
meridional flow; its angular velocity w = u_theta/r obeys

    d/dr (r^3 dw/dr) + d/dz (r^3 dw/dz) = 0

over the liquid's cross-section: the annulus Ri < r < Ro for 0 < z < L
(free surface at z = L: no shear, dw/dz = 0) and the disc 0 < r < Ro under
the bob's flat end, -Lb < z < 0; w = Omega on the bob (side and end
face), 0 on the cup (side and bottom).  The bob torque follows from the
dissipation: M Omega = 2 pi mu int r^3 |grad w|^2 dr dz.

Vertex-centred finite volumes on a grid with lines on r = Ri, Ro and
z = -Lb, 0, L (face coefficients: the exact integral of r^3 over the
liquid part of each dual face), solved directly, on three grids halving
the spacing, extrapolated with the observed order (Richardson).  The end
correction is c_L = M/M_Margules(L).  The annulus alone (no bottom, no
end: dw/dz = 0 at z = 0 as well) must give Margules' torque: the first
output line checks that.

Usage: stokesEndEffect.py Ri Ro L Lb [N]
    N: cells across the gap on the finest grid (default 64).
    Prints 'name: value' lines.
"""
import sys
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def grid_lines(pieces, h):
    """Nodes over consecutive intervals, each cut into about (b - a)/h cells."""
    nodes = [pieces[0][0]]
    for a, b in pieces:
        n = max(1, int(round((b - a)/h)))
        nodes.extend(np.linspace(a, b, n + 1)[1:])
    return np.array(nodes)


def bob_torque(Ri, Ro, L, Lb, N, with_end=True, mu=1.0, omega=1.0):
    """Bob torque on the grid of N cells across the gap."""
    h = (Ro - Ri)/N
    r = grid_lines([(0.0, Ri), (Ri, Ro)] if with_end else [(Ri, Ro)], h)
    z = grid_lines([(-Lb, 0.0), (0.0, L)] if with_end else [(0.0, L)], h)
    nr, nz = len(r), len(z)

    # Liquid cells (between grid lines), by their centres
    rc = 0.5*(r[1:] + r[:-1])[:, None]
    zc = 0.5*(z[1:] + z[:-1])[None, :]
    annulus = (rc > Ri) & (rc < Ro) & (zc > 0) & (zc < L)
    if with_end:
        liquid = annulus | ((rc < Ro) & (zc < 0) & (zc > -Lb))
    else:
        liquid = annulus
    # (pad with solid cells round the grid)
    cell = np.zeros((nr + 1, nz + 1), dtype=bool)
    cell[1:-1, 1:-1] = liquid

    # Dirichlet nodes: bob (r <= Ri, z >= 0) and cup (r >= Ro, z <= -Lb)
    R, Z = np.meshgrid(r, z, indexing="ij")
    eps = 1e-9*h
    onBob = (R < Ri + eps) & (Z > -eps) if with_end else (R < Ri + eps)
    onCup = (R > Ro - eps) | (Z < -Lb + eps) if with_end else (R > Ro - eps)
    value = np.where(onBob, omega, 0.0)
    touches = cell[:-1, :-1] | cell[1:, :-1] | cell[:-1, 1:] | cell[1:, 1:]
    unknown = touches & ~onBob & ~onCup
    index = -np.ones((nr, nz), dtype=np.int64)
    index[unknown] = np.arange(unknown.sum())

    # Edges along r: face at the midpoint, over the liquid half-cells
    # below and above; r^3 at the face
    dz = np.diff(z)
    halfBelow = np.zeros(nz)
    halfAbove = np.zeros(nz)
    halfBelow[1:] = 0.5*dz
    halfAbove[:-1] = 0.5*dz
    rm = 0.5*(r[1:] + r[:-1])
    width = cell[1:-1, :-1]*halfBelow[None, :] + cell[1:-1, 1:]*halfAbove[None, :]
    cR = rm[:, None]**3*width/np.diff(r)[:, None]            # (nr-1, nz)
    # Edges along z: face at the midpoint, int r^3 dr over the liquid
    # half-cells left and right
    left = np.zeros(nr)
    right = np.zeros(nr)
    left[1:] = (r[1:]**4 - (0.5*(r[1:] + r[:-1]))**4)/4
    right[:-1] = ((0.5*(r[1:] + r[:-1]))**4 - r[:-1]**4)/4
    cZ = (cell[:-1, 1:-1]*left[:, None] + cell[1:, 1:-1]*right[:, None])/dz[None, :]

    edges = [
        (np.s_[:-1, :], np.s_[1:, :], cR),
        (np.s_[:, :-1], np.s_[:, 1:], cZ),
    ]
    rows, cols, data = [], [], []
    rhs = np.zeros(int(unknown.sum()))
    for a, b, c in edges:
        for p, q in ((a, b), (b, a)):
            up, uq = unknown[p], unknown[q]
            ip, iq, cc, vq = index[p], index[q], c, value[q]
            m = up & (cc > 0)
            rows.append(ip[m]); cols.append(ip[m]); data.append(cc[m])
            mm = m & uq
            rows.append(ip[mm]); cols.append(iq[mm]); data.append(-cc[mm])
            md = m & ~uq
            np.add.at(rhs, ip[md], cc[md]*vq[md])
    n = rhs.size
    A = sp.csr_matrix(
        (np.concatenate(data), (np.concatenate(rows), np.concatenate(cols))),
        shape=(n, n))
    w = value.copy()
    w[unknown] = spla.spsolve(A.tocsc(), rhs)

    E = sum((c*(w[a] - w[b])**2).sum() for a, b, c in edges)
    return 2*np.pi*mu*E/omega


def margules(Ri, Ro, L, mu=1.0, omega=1.0):
    return 4*np.pi*mu*L*omega*Ri**2*Ro**2/(Ro**2 - Ri**2)


def end_correction(Ri, Ro, L, Lb, N=64):
    """c_L on three grids, extrapolated: (values, extrapolated, order)."""
    Mm = margules(Ri, Ro, L)
    c = [bob_torque(Ri, Ro, L, Lb, k)/Mm for k in (N//4, N//2, N)]
    d1, d2 = c[1] - c[0], c[2] - c[1]
    p = np.log(d1/d2)/np.log(2) if d2 != 0 and d1/d2 > 1 else 1.0
    return c, c[2] + d2/(2**p - 1), p


def main():
    a = sys.argv[1:]
    if len(a) < 4:
        sys.exit(__doc__)
    Ri, Ro, L, Lb = (float(v) for v in a[:4])
    N = int(a[4]) if len(a) > 4 else 64
    M0 = bob_torque(Ri, Ro, L, Lb, 16, with_end=False)
    print("annulusOnly_torqueError: %.3e" % (M0/margules(Ri, Ro, L) - 1))
    c, cx, p = end_correction(Ri, Ro, L, Lb, N)
    for k, v in zip((N//4, N//2, N), c):
        print("cL_N%d: %.6f" % (k, v))
    print("observedOrder: %.2f" % p)
    print("cL_uncertainty: %.1e" % abs(cx - c[2]))
    print("cL_extrapolated: %.6f" % cx)


if __name__ == "__main__":
    main()
