#!/usr/bin/python3
"""Creeping flow of a power-law (or Newtonian) liquid in a cup and bob with
a flat-ended bob: the reference torque of the cupAndBob3D scene,
independent of SPH.

At low Reynolds number the azimuthal flow between a turning bob and a fixed
cup is axisymmetric and decoupled from the meridional flow; its angular
velocity w = u_theta/r obeys

    d/dr (mu r^3 dw/dr) + d/dz (mu r^3 dw/dz) = 0,

mu = K gammaDot^(n - 1), gammaDot = r |grad w| (the shear rates r dw/dr
and r dw/dz of the azimuthal flow), with the viscosity floor of the
solver's power law (gammaDot at least gammaDotMin)
over the liquid's cross-section: the annulus Ri < r < Ro for 0 < z < L
(free surface at z = L: no shear, dw/dz = 0) and the disc 0 < r < Ro under
the bob's flat end, -Lb < z < 0; w = Omega on the bob (side and end
face), 0 on the cup (side and bottom).  The bob torque follows from the
dissipation: M Omega = 2 pi int mu r^3 |grad w|^2 dr dz.  A power law is
solved by Picard iteration on the viscosity (cell by cell, under-relaxed
geometrically) to a relative torque change below 1e-9.

Vertex-centred finite volumes on a grid with lines on r = Ri, Ro and
z = -Lb, 0, L (face coefficients: the exact integral of r^3 over the
liquid part of each dual face), solved directly, on three grids halving
the spacing, extrapolated with the observed order (Richardson).  The end
correction is c_L = M/M_Margules(L).  The annulus alone (no bottom, no
end: dw/dz = 0 at z = 0 as well) must give the exact infinite-cylinder
torque (Margules; for a power law M = 2 pi L Ri^2 K gammaDot_i^n with the
Krieger rate): the first output line checks that.

Usage: stokesEndEffect.py Ri Ro L Lb [N] [-powerLaw K n Omega [gammaDotMin]]
    N: cells across the gap on the finest grid (default 64); a power law
    needs the bob speed Omega [rad/s] (a Newtonian c_L does not depend on
    it).  Prints 'name: value' lines.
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


def bob_torque(Ri, Ro, L, Lb, N, with_end=True, law=None, omega=1.0):
    """Bob torque on the grid of N cells across the gap; law = None
    (Newtonian, mu = 1) or (K, n, gammaDotMin)."""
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
    # Edges along z: face at the midpoint, int r^3 dr over the liquid
    # half-cells left and right
    left = np.zeros(nr)
    right = np.zeros(nr)
    left[1:] = (r[1:]**4 - (0.5*(r[1:] + r[:-1]))**4)/4
    right[:-1] = ((0.5*(r[1:] + r[:-1]))**4 - r[:-1]**4)/4

    def assemble(cR, cZ):
        edges = [
            (np.s_[:-1, :], np.s_[1:, :], cR),
            (np.s_[:, :-1], np.s_[:, 1:], cZ),
        ]
        rows, cols, data = [], [], []
        rhs = np.zeros(int(unknown.sum()))
        for a, b, c in edges:
            for p, q in ((a, b), (b, a)):
                m = unknown[p] & (c > 0)
                rows.append(index[p][m]); cols.append(index[p][m]); data.append(c[m])
                mm = m & unknown[q]
                rows.append(index[p][mm]); cols.append(index[q][mm]); data.append(-c[mm])
                md = m & ~unknown[q]
                np.add.at(rhs, index[p][md], c[md]*value[q][md])
        n = rhs.size
        A = sp.csr_matrix(
            (np.concatenate(data), (np.concatenate(rows), np.concatenate(cols))),
            shape=(n, n))
        w = value.copy()
        w[unknown] = spla.spsolve(A.tocsc(), rhs)
        E = sum((c*(w[a] - w[b])**2).sum() for a, b, c in edges)
        return w, 2*np.pi*E/omega

    # Per-cell viscosity: the half-cell parts of each face coefficient
    def coefficients(mu):
        mup = np.zeros((nr + 1, nz + 1))
        mup[1:-1, 1:-1] = mu
        cR = rm[:, None]**3*(mup[1:-1, :-1]*cell[1:-1, :-1]*halfBelow[None, :]
                             + mup[1:-1, 1:]*cell[1:-1, 1:]*halfAbove[None, :])/np.diff(r)[:, None]
        cZ = (mup[:-1, 1:-1]*cell[:-1, 1:-1]*left[:, None]
              + mup[1:, 1:-1]*cell[1:, 1:-1]*right[:, None])/dz[None, :]
        return cR, cZ

    mu = np.ones((nr - 1, nz - 1))
    w, M = assemble(*coefficients(mu))
    if law is None:
        return M
    K, n, gMin = law
    for it in range(500):
        # Shear rate at the cell centres: r |grad w| from the four nodes
        dwdr = 0.5*((w[1:, :-1] - w[:-1, :-1]) + (w[1:, 1:] - w[:-1, 1:]))/np.diff(r)[:, None]
        dwdz = 0.5*((w[:-1, 1:] - w[:-1, :-1]) + (w[1:, 1:] - w[1:, :-1]))/dz[None, :]
        g = np.maximum(rc*np.hypot(dwdr, dwdz), gMin)
        muNew = K*g**(n - 1)
        mu = np.sqrt(mu*muNew) if it > 0 else muNew
        w, Mnew = assemble(*coefficients(mu))
        if abs(Mnew/M - 1) < 1e-9:
            return Mnew
        M = Mnew
    raise RuntimeError("Picard iteration did not converge")


def infinite_bob(Ri, Ro, L, law=None, omega=1.0):
    """Torque of length L of infinite cylinders: Margules, or the power
    law's exact relation (Krieger bob shear rate)."""
    if law is None:
        return 4*np.pi*L*omega*Ri**2*Ro**2/(Ro**2 - Ri**2)
    K, n, _ = law
    g = 2*omega/(n*(1 - (Ro/Ri)**(-2/n)))
    return 2*np.pi*L*Ri**2*K*g**n


def end_correction(Ri, Ro, L, Lb, N=64, law=None, omega=1.0):
    """c_L on three grids, extrapolated: (values, extrapolated, order)."""
    Mm = infinite_bob(Ri, Ro, L, law, omega)
    c = [bob_torque(Ri, Ro, L, Lb, k, law=law, omega=omega)/Mm
         for k in (N//4, N//2, N)]
    d1, d2 = c[1] - c[0], c[2] - c[1]
    p = np.log(d1/d2)/np.log(2) if d2 != 0 and d1/d2 > 1 else 1.0
    return c, c[2] + d2/(2**p - 1), p


def main():
    a = sys.argv[1:]
    law, omega = None, 1.0
    if "-powerLaw" in a:
        k = a.index("-powerLaw")
        K, n, omega = (float(v) for v in a[k + 1:k + 4])
        rest = a[k + 4:]
        gMin = float(rest[0]) if rest and not rest[0].startswith("-") else 0.0
        law = (K, n, gMin)
        a = a[:k]
    if len(a) < 4:
        sys.exit(__doc__)
    Ri, Ro, L, Lb = (float(v) for v in a[:4])
    N = int(a[4]) if len(a) > 4 else 64
    M0 = bob_torque(Ri, Ro, L, Lb, 16, with_end=False, law=law, omega=omega)
    print("annulusOnly_torqueError: %.3e" % (M0/infinite_bob(Ri, Ro, L, law, omega) - 1))
    c, cx, p = end_correction(Ri, Ro, L, Lb, N, law, omega)
    for k, v in zip((N//4, N//2, N), c):
        print("cL_N%d: %.6f" % (k, v))
    print("observedOrder: %.2f" % p)
    print("cL_uncertainty: %.1e" % abs(cx - c[2]))
    print("cL_extrapolated: %.6f" % cx)


if __name__ == "__main__":
    main()
