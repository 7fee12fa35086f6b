#!/usr/bin/python3
"""Measures and compares the drum runs of tests/validation/demLiggghtsCrossCheck/run.

    analyse.py OUT TSETTLE TSKIP SEED...

OUT/seed<S>/liggghts holds LIGGGHTS' settled.dump and torque.txt (in.drum.liggghts), OUT/seed<S>/
slurry our case (its checkpoint at TSETTLE and postProcessing/grainsWallLoads/<TSETTLE>/).  For
each code and packing (seed):

  phi     packing fraction of the settled bed (t = TSETTLE) in a core region at least two
          diameters from the drum's side, from its end caps and below the bed's surface: the
          fraction of a regular grid of points (spacing d/20) in the region that lies inside a
          sphere;
  Z       mean particle-particle contact number of the settled bed, 2 (touching pairs)/N, pairs
          touching when their centres are closer than the sum of the radii (the same count for
          both codes, from the positions); the codes' own counts are printed alongside;
  T       time-mean torque of the particles on the drum about its axis (+y) in the rotating
          state, from TSETTLE + TSKIP to the end (both codes write means over the same blocks
          of DEM steps).

The tolerance of each quantity comes from the scatter between packings: with n packings per
code, s the pooled standard deviation of the n values about each code's mean (2(n - 1) degrees
of freedom), the codes agree if their means differ by less than
    t_{0.995, 2(n-1)} s sqrt(2/n),
the two-sided 1 % limit of the difference of two means drawn from one population (Student's
t): a real difference between the codes larger than the scatter of the scene itself fails.
Also printed: the standard error of each run's time-mean torque (means of 5 blocks).
Writes OUT/summary.dat and results.md next to this script; prints PASS/FAIL lines.
"""
import math
import os
import sys

import h5py
import numpy as np
from scipy import stats
from scipy.spatial import cKDTree

import make_drum as drum

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "regression", "demTools"))
from demState import columns, read_set  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


# ------------------------------------------------------------------ reading

def read_dump(path):
    """Positions, radii (sorted by id) and the per-atom contact counts of a LIGGGHTS dump."""
    lines = open(path).read().split("\n")
    i = lines.index([l for l in lines if l.startswith("ITEM: ATOMS")][0])
    hdr = lines[i].split()[2:]
    a = np.array([[float(v) for v in l.split()] for l in lines[i + 1:] if l.strip()])
    c = {k: j for j, k in enumerate(hdr)}
    a = a[np.argsort(a[:, c["id"]])]
    return a[:, [c["x"], c["y"], c["z"]]], a[:, c["radius"]], a[:, c["c_cn"]]


def read_h5(path, name="grains"):
    s = read_set(path, name)
    return s["position"], s["radius"]


def time_name(case, t):
    """The directory name of time t in a case (OpenFOAM's, whatever its precision)."""
    best = None
    for d in os.listdir(case):
        try:
            v = float(d)
        except ValueError:
            continue
        if abs(v - t) < 1e-9 and os.path.isdir(os.path.join(case, d)):
            best = d
    if best is None:
        raise RuntimeError("%s: no time %g" % (case, t))
    return best


# ------------------------------------------------------------------ measures

def surface_height(x, R):
    """Height of the bed's free surface: the mean z of the highest particle in each of the
    columns (d x d in x, y) over the middle half of the drum's width, plus a radius."""
    d = 2*R.max()
    sel = np.abs(x[:, 0]) < 0.5*drum.R
    top = {}
    for p, r in zip(x[sel], R[sel]):
        k = (int(math.floor(p[0]/d)), int(math.floor(p[1]/d)))
        top[k] = max(top.get(k, -1), p[2] + r)
    return float(np.mean(list(top.values())))


def core_region_points(zTop, d):
    """Grid points (spacing d/20) of the core region: r <= R - 2d from the axis,
    2d <= y <= L - 2d, z <= zTop."""
    h = d/20
    rMax = drum.R - 2*d
    xs = np.arange(-rMax + 0.5*h, rMax, h)
    ys = np.arange(2*d + 0.5*h, drum.L - 2*d, h)
    zs = np.arange(-rMax + 0.5*h, zTop, h)
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    keep = X**2 + Z**2 <= rMax**2
    xz = np.stack([X[keep], Z[keep]], axis=1)
    pts = np.empty((len(xz)*len(ys), 3))
    pts[:, 0] = np.repeat(xz[:, 0], len(ys))
    pts[:, 2] = np.repeat(xz[:, 1], len(ys))
    pts[:, 1] = np.tile(ys, len(xz))
    return pts


def packing_fraction(x, R, pts):
    dist, _ = cKDTree(x).query(pts, k=1)
    return float(np.mean(dist <= R.max()))


def contact_number(x, R):
    pairs = cKDTree(x).query_pairs(2*R.max(), output_type="ndarray")
    dd = np.linalg.norm(x[pairs[:, 0]] - x[pairs[:, 1]], axis=1)
    touching = dd < R[pairs[:, 0]] + R[pairs[:, 1]]
    return 2.0*np.count_nonzero(touching)/len(x)


def window_mean(t, T, t0):
    """Mean of T over t > t0 and the standard error from 5 blocks."""
    sel = t > t0 + 1e-12
    v = T[sel]
    blocks = np.array_split(v, 5)
    bm = np.array([b.mean() for b in blocks])
    return float(v.mean()), float(bm.std(ddof=1)/math.sqrt(len(bm))), int(sel.sum())


def wall_times(lig, our):
    """Loop/wall time [s] of each code's run (LIGGGHTS: its 'Loop time' lines; ours: the run
    summaries of the two stages)."""
    tl = sum(float(l.split()[3]) for l in open(os.path.join(lig, "log.liggghts"))
             if l.startswith("Loop time"))
    to = 0.0
    for log in ("log.settle", "log.turn"):
        for l in open(os.path.join(our, log)):
            if l.startswith("Run summary"):
                to += float(l.split()[-3])
    return tl, to


# ------------------------------------------------------------------ main

QUANTITIES = [
    ("phi", "packing fraction, settled bed (core)", "%.4f"),
    ("Z", "contact number Zpp, settled bed", "%.3f"),
    ("T", "drum torque about its axis [N m]", "%.4e"),
    ("Zr", "contact number Zpp, turning", "%.3f"),
]


def main():
    out, tSettle, tSkip = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    seeds = [int(s) for s in sys.argv[4:]]
    d = drum.D
    runs = {"LIGGGHTS": [], "slurryFoam": []}
    zTops = []
    raw = {}
    for s in seeds:
        base = os.path.join(out, "seed%d" % s)
        lig = os.path.join(base, "liggghts")
        our = os.path.join(base, "slurry")
        xL, RL, cnL = read_dump(os.path.join(lig, "settled.dump"))
        xO, RO = read_h5(os.path.join(our, time_name(our, tSettle), "particles.h5"))
        # LIGGGHTS 'fix ave/time' lines: step, F (3), T (3), Z; means over the same
        # blocks of DEM steps as our wallLoads.dat lines
        tq = np.loadtxt(os.path.join(lig, "torque.txt"), comments="#", ndmin=2)
        dt = float(open(os.path.join(lig, "dt")).read())
        pp = os.path.join(our, "postProcessing")
        wl = columns(os.path.join(pp, "grainsWallLoads",
                                  time_name(os.path.join(pp, "grainsWallLoads"), tSettle), "wallLoads.dat"))
        c0 = columns(os.path.join(pp, "grainsContacts", "0", "contacts.dat"))
        c1 = columns(os.path.join(pp, "grainsContacts",
                                  time_name(os.path.join(pp, "grainsContacts"), tSettle), "contacts.dat"))
        raw[s] = dict(
            LIGGGHTS=dict(x=xL, R=RL, own=float(cnL.mean()), t=tq[:, 0]*dt, T=tq[:, 5], tZ=tq[:, 0]*dt, Z=tq[:, 7]),
            slurryFoam=dict(x=xO, R=RO, own=float(c0["Zpp"][np.argmin(np.abs(c0["Time"] - tSettle))]),
                            t=wl["Time"], T=wl["drum:Taxial"], tZ=c1["Time"], Z=c1["Zpp"]),
            times=wall_times(lig, our))
        zTops += [surface_height(xL, RL), surface_height(xO, RO)]
    # one core region for every run: two diameters below the lowest surface found
    zSurf = min(zTops)
    zTop = zSurf - 2*d
    pts = core_region_points(zTop, d)
    for s in seeds:
        for code in ("LIGGGHTS", "slurryFoam"):
            r = raw[s][code]
            Tm, Terr, nT = window_mean(r["t"], r["T"], tSettle + tSkip)
            Zr, Zerr, nZ = window_mean(r["tZ"], r["Z"], tSettle + tSkip)
            # the tilt of the bed that the torque implies: in the time mean the drum's torque
            # balances that of gravity, M g x_cm, x_cm = r_cm sin(tilt), r_cm of the settled bed
            c = r["x"].mean(axis=0)
            M = drum.RHO*np.pi/6*np.sum((2*r["R"])**3)
            tilt = math.degrees(math.asin(min(1.0, abs(Tm)/(M*9.81*math.hypot(c[0], c[2])))))
            runs[code].append(dict(seed=s, phi=packing_fraction(r["x"], r["R"], pts), tilt=tilt,
                                   Z=contact_number(r["x"], r["R"]), Zown=r["own"], T=Tm, Terr=Terr,
                                   Zr=Zr, nT=nT, tEnd=float(r["t"].max()),
                                   wall=raw[s]["times"][0 if code == "LIGGGHTS" else 1]))

    n = len(seeds)
    rows = []
    ok = n > 1
    for key, label, fmt in QUANTITIES:
        a = np.array([r[key] for r in runs["LIGGGHTS"]])
        b = np.array([r[key] for r in runs["slurryFoam"]])
        mA, mB = a.mean(), b.mean()
        if n > 1:
            sd = math.sqrt((((a - mA)**2).sum() + ((b - mB)**2).sum())/(2*(n - 1)))
            tq = stats.t.ppf(0.995, 2*(n - 1))
            tol = tq*sd*math.sqrt(2.0/n)
        else:
            sd, tq, tol = float("nan"), float("nan"), float("nan")
        diff = mB - mA
        passed = n > 1 and abs(diff) <= tol
        ok = ok and passed
        rows.append(dict(key=key, label=label, fmt=fmt, a=a, b=b, mA=mA, mB=mB, diff=diff, sd=sd,
                         tq=tq, tol=tol, passed=passed))

    # ---------------------------------------------------------------- report
    region = ("core region r <= %.4g m from the axis, %.4g <= y <= %.4g m, z <= %.4g m "
              "(2 d below the lowest bed surface found, %.4g m; %d grid points)"
              % (drum.R - 2*d, 2*d, drum.L - 2*d, zTop, zSurf, len(pts)))
    per = ["| seed | code | phi | Zpp settled (own count) | T [N m] (std. error) | tilt [deg] | Zpp turning | run time [s] |",
           "|---|---|---|---|---|---|---|---|"]
    for i, s in enumerate(seeds):
        for code in ("LIGGGHTS", "slurryFoam"):
            r = runs[code][i]
            per.append("| %d | %s | %.4f | %.3f (%.3f) | %.4e (%.1e) | %.1f | %.3f | %.0f |"
                       % (s, code, r["phi"], r["Z"], r["Zown"], r["T"], r["Terr"], r["tilt"], r["Zr"], r["wall"]))
    summ = ["| quantity (mean of %d packings) | LIGGGHTS | slurryFoam | difference | scatter s | tolerance | result |" % n,
            "|---|---|---|---|---|---|---|"]
    for q in rows:
        summ.append("| %s | %s | %s | %+.2f %% | %.2e (%.2f %%) | %.2e (%.2f %%) | %s |"
                    % (q["label"], q["fmt"] % q["mA"], q["fmt"] % q["mB"], 100*q["diff"]/abs(q["mA"]),
                       q["sd"], 100*q["sd"]/abs(q["mA"]), q["tol"], 100*q["tol"]/abs(q["mA"]),
                       "PASS" if q["passed"] else "FAIL"))
    verdict = ["%s %s: LIGGGHTS %s, slurryFoam %s, difference %+.2f %%, tolerance %.2f %%"
               % ("PASS" if q["passed"] else "FAIL", q["label"], q["fmt"] % q["mA"], q["fmt"] % q["mB"],
                  100*q["diff"]/abs(q["mA"]), 100*q["tol"]/abs(q["mA"])) for q in rows]
    print("Packing fraction in the " + region)
    print()
    print("\n".join(per))
    print()
    print("\n".join(summ))
    print()
    print("\n".join(verdict))

    with open(os.path.join(out, "summary.dat"), "w") as f:
        f.write("# seed code phi Zpp Zown T Terr Zturning walltime\n")
        for i, s in enumerate(seeds):
            for code in ("LIGGGHTS", "slurryFoam"):
                r = runs[code][i]
                f.write("%d %s %.6f %.5f %.5f %.6e %.3e %.5f %.1f\n"
                        % (s, code, r["phi"], r["Z"], r["Zown"], r["T"], r["Terr"], r["Zr"], r["wall"]))

    wall = os.environ.get("WALL", "?")
    tEnd = float(os.environ.get("TEND", "nan"))
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write(RESULTS.format(
            N=drum.N, D=1e3*drum.D, R=1e3*drum.R, L=1e3*drum.L, NT=drum.NT,
            dt=os.environ.get("DT", "?"), rpm=os.environ.get("RPM", "?"),
            tSettle=tSettle, tSkip=tSkip, t0=tSettle + tSkip, tEnd=tEnd,
            n=n, seeds=" ".join(str(s) for s in seeds), dof=2*(n - 1),
            tq=rows[0]["tq"], fac=rows[0]["tq"]*math.sqrt(2.0/n) if n > 1 else float("nan"),
            region=region, per="\n".join(per), summ="\n".join(summ),
            verdict="\n".join("    " + v for v in verdict), wall=wall))
    return ok


RESULTS = """# DEM cross-check against LIGGGHTS 3.8: settled bed and rotating drum

Written by `tests/validation/demLiggghtsCrossCheck/run` (its header and `analyse.py` describe the
method). {N} spheres of d = {D:g} mm (rho 2800, Y 1e7 Pa, nu 0.3, e 0.3, mu_s 0.5, EPSD rolling
friction 0.1) in a closed drum, radius {R:g} mm, length {L:g} mm, flat end caps, one STL of
{NT} segments around (`make_drum.py`) as LIGGGHTS' mesh and our triSurface wall; the drum has the
particles' elastic constants, restitution and friction and no rolling friction (see the notes).
Contact law of `tests/benchmarks/dem` (LIGGGHTS `hertz tangential history rolling_friction epsd2`,
limitForce off; ours `hertz mindlin viscoelastic epsd`, `allowAttraction true`), DEM step {dt} s
(0.11 of the Rayleigh time), skin 1e-4 m, 1 thread / 1 rank each.  One random loose packing per
seed ({seeds}) is fed to both codes; it settles for {tSettle:g} s, then the drum turns at {rpm} rpm
(about +y) to t = {tEnd:g} s.

Measured: the packing fraction of the settled bed (t = {tSettle:g} s) in the {region}; the mean
particle-particle contact number 2 n_pairs/N of the settled bed, pairs counted from the positions
in the same way for both codes (in brackets: the code's own count); the torque of the particles on
the drum about its axis and the codes' own mean contact number, time means over {t0:g} s < t <=
{tEnd:g} s (the avalanching state: the bed has been lifted to its dynamic angle of repose in the
first 0.2 turns; the standard error in brackets is that of the means of 5 blocks of the window).
Tilt: the angle by which the bed's centre of mass stands off the vertical below the axis that the
torque implies (time mean: T = M g r_cm sin(tilt), r_cm of the settled bed), a plausibility
check (the dynamic angle of repose of such a bed is 30-40 deg).  Run time: LIGGGHTS' loop times,
our solver's run summaries.

{per}

{summ}

{verdict}

**Tolerance.** Two codes with the same contact law, started from the same packing, do not
produce the same trajectory: the settling and the avalanches are chaotic, the round-off of two
different codes (and the small differences of their algorithms, see the notes) separates the
runs within the first collisions, and each code's result is one sample of the scene's
statistics.  The scale against which a difference between the codes can be judged is therefore
the scatter of the scene itself: s is the pooled standard deviation between packings within each
code ({dof} degrees of freedom), and the codes agree when their means over the {n} packings
differ by less than t(0.995, {dof}) s sqrt(2/{n}) = {fac:.2f} s (t = {tq:.2f}), the two-sided 1 %
limit of the difference of two means drawn from one population.  A scatter-based tolerance
shrinks as packings are added (-seeds); a real difference between the codes would not.

Resolution: with 3 packings the tolerance is about 2 % for each quantity, so this check would
only just catch the 2.1 % torque discrepancy of the first note below; each packing added
(`-seeds "1 2 3 4 5"`, a few minutes of CPU per code) narrows it (as
t(0.995, 2(n-1)) sqrt(2/n)).

Wall time of the whole run (6 runs, two at a time on the 2-core machine, with other jobs on it):
{wall}.

## Notes (what the set-up works around)

- LIGGGHTS 3.8's rolling models at a wall use the particle's own angular velocity
  (`surface_model_default.h`: `wr = omega_i` for `is_wall`), not its angular velocity relative to
  a moving mesh, and `fix mesh/surface/stress` sums only (contact point - reference) x force into
  the mesh's torque, leaving out the rolling couple.  Our solver takes the spin relative to the
  wall and adds the couple to the wall's torque.  With rolling friction 0.1 at the drum, a bed
  that turns with the drum (spin = the drum's) carries the full rolling torque mu_r R F_n at every
  wall contact in LIGGGHTS and none in ours: in a trial run (seed 1) LIGGGHTS' torque was larger in
  magnitude by 1.1e-6 N m (2-7 %) throughout the rigid lift, which is mu_r R sum(F_n) for a
  wall load of about the bed's weight, and by 2.1 % in the turning state (-7.14e-5 against
  -6.99e-5 N m, over 0.45-1.65 s).  Hence no rolling friction at the drum in both codes; the
  codes' torques during the lift then differ by less than 0.5e-6 N m, of either sign.
- Remaining differences of the contact law (LIGGGHTS `tangential_model_history.h`,
  `rolling_model_epsd2.h`, against our `contactLaw.H`): LIGGGHTS projects the stored tangential
  overlap on the tangent plane without keeping its length (ours rotates it) and does not cap the
  damped tangential force at the Coulomb limit while sticking (ours does); its EPSD2 rolling
  spring torque is not rotated with the contact (ours is).  Both codes use the particle's mass
  and radius as the effective ones for a wall contact.
- OpenFOAM's STL reader stores the points in single precision: our drum is the LIGGGHTS mesh to
  within 2e-10 m.
- LIGGGHTS 3.8 crashes (segmentation fault in `InputMeshTri::meshtrifile`) when it reads an STL
  with `-screen none`: the run sends the screen output to a file instead.
"""


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
