#!/usr/bin/python3
"""PySPH side of the slurryFoam SPH benchmark (tests/benchmarks/sph/run).

The same scene as the slurryFoam cases: a 3-D box fully periodic in x, y, z
of Newtonian liquid on a cubic lattice of spacing dx (cell-centred), at rest
with uniform random velocities of amplitude U per component, h = hdx dx,
Wendland C2 kernel (PySPH's WendlandQuintic), Tait EOS gamma = 7, fixed dt,
no walls.  PySPH's own WCSPH scheme (pysph.sph.scheme.WCSPHScheme):
continuity equation, TaitEOS, MomentumEquation without artificial
viscosity (alpha = beta = 0), LaminarViscosity (nu), XSPH, predictor-
corrector integrator (two force evaluations per step).

Adapted from the peer scene shared for side-by-side runs (pysph_channel.py).
Run with /usr/bin/python3 (Debian's python3-pysph).  Prints one line

    PYSPH N=<particles> steps=<n> wall=<s> psps=<particle-steps/s> \
        evals_per_step=2 compile=<s>

where wall is the time of the solver loop only (set-up and the one-off
Cython compile excluded, reported as compile=).
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--n', type=int, required=True,
                    help='particles per axis (N = n^3)')
    ap.add_argument('--steps', type=int, default=20)
    ap.add_argument('--dx', type=float, default=1e-4)
    ap.add_argument('--hdx', type=float, default=1.3)
    ap.add_argument('--rho0', type=float, default=1000.0)
    ap.add_argument('--mu', type=float, default=1e-3)
    ap.add_argument('--c0', type=float, default=0.1)
    ap.add_argument('--dt', type=float, default=2e-4)
    ap.add_argument('--jitter', type=float, default=1e-3)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--openmp', action='store_true')
    ap.add_argument('--outdir', default=None)
    a = ap.parse_args()

    from pysph.base.nnps import DomainManager
    from pysph.base.utils import get_particle_array_wcsph
    from pysph.base.kernels import WendlandQuintic
    from pysph.solver.application import Application
    from pysph.sph.scheme import WCSPHScheme

    n, dx = a.n, a.dx
    L = n * dx
    h = a.hdx * dx
    nu = a.mu / a.rho0

    class Box(Application):
        def create_domain(self):
            return DomainManager(xmin=0, xmax=L, ymin=0, ymax=L, zmin=0,
                                 zmax=L, periodic_in_x=True,
                                 periodic_in_y=True, periodic_in_z=True)

        def create_particles(self):
            s = (np.arange(n) + 0.5) * dx
            x, y, z = np.meshgrid(s, s, s, indexing='ij')
            rng = np.random.default_rng(a.seed)
            vel = a.jitter * (2 * rng.random((3, x.size)) - 1)
            fluid = get_particle_array_wcsph(
                name='fluid', x=x.ravel(), y=y.ravel(), z=z.ravel(),
                u=vel[0], v=vel[1], w=vel[2])
            fluid.m[:] = a.rho0 * dx**3
            fluid.rho[:] = a.rho0
            fluid.h[:] = h
            return [fluid]

        def create_scheme(self):
            return WCSPHScheme(
                fluids=['fluid'], solids=[], dim=3, rho0=a.rho0, c0=a.c0,
                h0=h, hdx=a.hdx, alpha=0.0, beta=0.0, nu=nu)

        def configure_scheme(self):
            self.scheme.configure_solver(
                kernel=WendlandQuintic(dim=3), dt=a.dt,
                tf=a.steps * a.dt * (1 - 1e-9), pfreq=10**9,
                adaptive_timestep=False)

    outdir = a.outdir or tempfile.mkdtemp(prefix='pysph_box_')
    argv = ['-d', outdir, '--disable-output', '-q', '--pfreq', str(10**9),
            '--openmp' if a.openmp else '--no-openmp']
    app = Box(fname='box')
    t0 = time.time()
    app.setup(argv)
    t1 = time.time()
    app.solve()
    t2 = time.time()
    steps = int(app.solver.count)
    N = n**3
    wall = t2 - t1
    print('PYSPH N=%d steps=%d wall=%.4f psps=%.5g evals_per_step=2 '
          'compile=%.1f' % (N, steps, wall, N * steps / wall, t1 - t0))
    sys.stdout.flush()


if __name__ == '__main__':
    main()
