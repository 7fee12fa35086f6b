#!/usr/bin/python3
"""Relative viscosity of the runs of ./run against the published laws.

Usage: analyse.py runsDir outputDir

Reads <runsDir>/<carrier>_<phi>/postProcessing/viscometer/0/steadyTorque.dat
(the steady bob torque per speed, with its deviation over the window) and
torque.dat (the parts: liquid, solids, the suspension stress in the
liquid's viscosity, the solids' lubrication films), and writes
<outputDir>/results-<closure>.md and muR-<closure>.png, the closure
(hydrodynamic or lubrication) read from the runs' constant/ files.

References (mu_r = eta_suspension / eta_liquid, non-Brownian spheres):
  Einstein (1906/1911)           1 + 2.5 phi                 (phi <= 0.05)
  Batchelor & Green (1972)       1 + 2.5 phi + 5.2 phi^2     (simple shear estimate, phi <= 0.25)
  Krieger & Dougherty (1959)     (1 - phi/0.58)^(-2.5*0.58)
  Boyer, Guazzelli & Pouliquen (2011, PRL 107 188301): mu(J)/J at
      J = (phi_m/phi - 1)^2, mu(J) = mu1 + (mu2 - mu1)/(1 + J0/J) + J
      + 2.5 phi_m J^0.5, mu1 0.32, mu2 0.7, J0 0.005, phi_m 0.585
  Chateau, Ovarlez & Trung (2008): a power-law carrier (K, n) gives a
      power law of the same n, K(phi)/K = (1-phi)^((1-n)/2) mu_r^((1+n)/2)
      with the Newtonian mu_r(phi) (here Boyer's, and the measured one).
"""
import glob
import math
import os
import subprocess
import sys

import numpy as np


def einstein(phi):
    return 1 + 2.5 * phi


def batchelorGreen(phi):
    return 1 + 2.5 * phi + 5.2 * phi**2


def kriegerDougherty(phi, phiM=0.58, intrinsic=2.5):
    return (1 - phi / phiM) ** (-intrinsic * phiM)


def boyer(phi, mu1=0.32, mu2=0.7, J0=0.005, phiM=0.585):
    J = (phiM / phi - 1) ** 2
    mu = mu1 + (mu2 - mu1) / (1 + J0 / J) + J + 2.5 * phiM * math.sqrt(J)
    return mu / J


def boyerHydrodynamic(phi, phiM=0.585):
    return 1 + 2.5 * phi / (1 - phi / phiM)


def chateau(phi, n, muR):
    return (1 - phi) ** ((1 - n) / 2) * muR ** ((1 + n) / 2)


def readTorque(case):
    """torque.dat's rows (a line still being written is left out)"""
    f = os.path.join(case, "postProcessing/viscometer/0/torque.dat")
    rows = [l.split() for l in open(f) if not l.startswith("#")]
    n = len(rows[0]) if rows else 0
    return np.array([list(map(float, r)) for r in rows if len(r) == n])


def readSteady(case):
    f = os.path.join(case, "postProcessing/viscometer/0/steadyTorque.dat")
    if not os.path.isfile(f):
        return None
    rows = [list(map(float, l.split())) for l in open(f) if not l.startswith("#")]
    return rows or None


def schedule(case):
    """rampTime and the shortest window of the case's viscometerProperties"""
    import re
    t = open(os.path.join(case, "constant/viscometerProperties")).read()
    ramp = re.search(r"^rampTime\s+([0-9.e+-]+);", t, re.M)
    win = re.search(r"^\s+window\s+([0-9.e+-]+);", t, re.M)
    return (float(ramp.group(1)) if ramp else float("nan"),
            float(win.group(1)) if win else float("nan"))


def closureOf(case):
    """'lubrication' (the solids' films, the liquid's relative viscosity
    law named) or 'hydrodynamic' (the law in the liquid's viscosity)"""
    import re
    dem = os.path.join(case, "constant/demProperties")
    coupling = open(os.path.join(case, "constant/couplingProperties")).read()
    law = re.search(r"^\s*relativeViscosity\s+(\w+);", coupling, re.M)
    law = law.group(1) if law else "BoyerHydrodynamic"
    lub = re.search(r"^lubrication\s+\{([^}]*)\}", open(dem).read(), re.M)
    return ("lubrication", law, lub.group(1).strip()) if lub else ("hydrodynamic", law, "")


def batchError(case, w, nBatches=8):
    """Standard error of the window's mean torque from nBatches batch
    means (the steps' torques are correlated: their deviation over the
    window overstates the error of the mean)"""
    T = readTorque(case)
    sel = (T[:, 0] > w[7]) & (T[:, 0] <= w[5] * (1 + 1e-12))
    t, M = T[sel, 0], T[sel, 4]
    dt = np.diff(np.concatenate([[w[7]], t]))
    edges = np.linspace(w[7], w[5], nBatches + 1)
    means = []
    for a, b in zip(edges[:-1], edges[1:]):
        k = (t > a) & (t <= b * (1 + 1e-12))
        if k.any():
            means.append(np.sum(M[k] * dt[k]) / np.sum(dt[k]))
    means = np.array(means)
    return means.std(ddof=1) / math.sqrt(len(means)) if len(means) > 1 else float("nan")


def readParts(case, window):
    """Mean parts of the torque over [windowStart, tEnd] of each speed."""
    f = os.path.join(case, "postProcessing/viscometer/0/torque.dat")
    names = None
    for l in open(f):
        if l.startswith("# Time"):
            names = l[2:].split()
            break
    T = readTorque(case)
    parts = []
    for w in window:
        sel = (T[:, 0] > w[7]) & (T[:, 0] <= w[5] * (1 + 1e-12))
        parts.append({n: T[sel, k].mean() for k, n in enumerate(names) if k >= 4})
    return parts


def stopReason(case):
    """The first line of a run's fatal error ('': none)"""
    log = os.path.join(case, "log.sphDemFoam")
    if not os.path.isfile(log):
        return ""
    lines = open(log).read().splitlines()
    for k, l in enumerate(lines):
        if "FOAM FATAL" in l:
            return next((x.strip() for x in lines[k + 1:] if x.strip()), "")
    return ""


def provisional(case):
    """A case still running (no speed recorded): the mean torque over the
    last half of the steps after its ramp, as a steadyTorque.dat row with
    steady flag -1; None if there is no such half yet"""
    f = os.path.join(case, "postProcessing/viscometer/0/torque.dat")
    if not os.path.isfile(f):
        return None
    ramp, win = schedule(case)
    T = readTorque(case)
    if T.size == 0:
        return None
    # (the steps of the speed in progress, after its ramp)
    T = T[T[:, 1] == T[-1, 1]]
    start = T[0, 0] + ramp
    if T[-1, 0] < start + win:
        return None
    t0 = 0.5 * (start + T[-1, 0])
    sel = T[:, 0] > t0
    return [[T[-1, 2], T[-1, 3], T[sel, 4].mean(), T[sel, 4].std(), start, T[-1, 0], -1, t0]]


def main():
    runs, outDir = sys.argv[1], sys.argv[2]
    cases = {}
    for d in sorted(glob.glob(os.path.join(runs, "[np]_*"))):
        carrier, phi = os.path.basename(d).split("_", 1)
        rows = readSteady(d) or []
        nSpeeds = 2 if carrier == "p" else 1
        if len(rows) < nSpeeds:
            rows += provisional(d) or []
        rows = rows[:nSpeeds]
        if rows:
            cases[(carrier, float(phi))] = (d, rows)
    if ("n", 0.0) not in cases:
        print("FAIL: no liquid-alone reference run (n_0) in", runs)
        return 1

    commit = subprocess.run(
        ["git", "-C", os.path.dirname(os.path.abspath(__file__)), "rev-parse", "--short", "HEAD"],
        capture_output=True, text=True).stdout.strip()
    date = subprocess.run(["date", "-u", "+%Y-%m-%d"], capture_output=True, text=True).stdout.strip()

    solidCases = [d for (c, phi), (d, rows) in cases.items() if phi > 0]
    closure, law, lubEntry = closureOf(solidCases[0]) if solidCases else ("hydrodynamic", "BoyerHydrodynamic", "")
    if closure == "lubrication":
        closureText = [
            "The liquid carries the far field of the suspension stress (`relativeViscosity %s`)," % law,
            "the solids their lubrication films (`lubrication { %s }` in demProperties:" % lubEntry,
            "squeeze and shear, Jeffrey & Onishi 1984, implicit) and their DEM contacts (friction 0.5);",
            "the near-field and contact stresses are not imposed: they come from the spheres' motion.",
        ]
    else:
        closureText = [
            "The liquid carries the suspension stress of `couplingProperties`' default",
            "(BoyerHydrodynamic: 1 + 2.5 phi/(1 - phi/0.585)), the DEM contacts (friction 0.5) their own.",
        ]
    viscous = "implicit" if "implicit" in open(os.path.join(cases[("n", 0.0)][0], "constant/sphProperties")).read() else "explicit"

    refCase, refRows = cases[("n", 0.0)]
    ref = refRows[0]
    T0, s0 = ref[2], batchError(refCase, ref)
    lines = [
        "# Relative viscosity of a suspension of equal spheres",
        "",
        "Written by `tests/validation/suspensionViscosity/analyse.py` from the runs of",
        "`tests/validation/suspensionViscosity/run`, analysed %s at commit %s." % (date, commit),
        "",
        "Shear cell: the sector3D narrow gap (5.9 d, Ri/Ro 0.922, periodic round and along the axis),",
        "100 um neutrally buoyant spheres at random in a Newtonian liquid of 0.004 Pa s at 48.7 rpm",
        "(Re_p = St = 0.04), the liquid's viscosity %s. Closure: **%s**." % (viscous, closure),
    ] + closureText + [
        "mu_r = steady torque / the liquid's alone in the same cell; +- one standard error (batch means, 8 batches of each window).",
        "Shares: of the torque, the part that the suspension stress in the liquid's viscosity gives,",
        "the part of the solids' lubrication films on the bob, and of their contacts with it.",
        "",
        "| phi | mu_r | +- | suspension share | lubrication share | contact share | Einstein | Batchelor-Green | Krieger-Dougherty | Boyer 2011 | Boyer's hydrodynamic part | error vs reference | ramp, window [s]; measured over; state |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    pts = []
    failures = 0
    for (carrier, phi), (d, rows) in sorted(cases.items()):
        if carrier != "n" or phi == 0:
            continue
        r = rows[0]
        muR = r[2] / T0
        err = muR * math.hypot(batchError(d, r) / r[2], s0 / T0)
        parts = readParts(d, rows)[0]
        tot = parts["torque"]
        susp = parts.get("liquid.suspension", 0.0) / tot
        lub = parts.get("solids.lubrication", 0.0) / tot
        cont = parts.get("solids", 0.0) / tot - lub
        if phi <= 0.05:
            refName, refVal = "Einstein", einstein(phi)
            ok = abs((muR - 1) - 2.5 * phi) <= 0.10 * 2.5 * phi
            what = "excess %+.1f %% (+- %.1f %%) of 2.5 phi (10 %% allowed)" % (
                100 * ((muR - 1) / (2.5 * phi) - 1), 100 * err / (2.5 * phi))
        elif phi <= 0.25:
            refName, refVal = "Batchelor-Green", batchelorGreen(phi)
            ok = abs(muR / refVal - 1) <= 0.10
            what = "%+.1f %% vs Batchelor-Green (10 %% allowed)" % (100 * (muR / refVal - 1))
        else:
            refName, refVal = "Boyer", boyer(phi)
            ok = abs(muR / refVal - 1) <= 0.25
            what = "%+.1f %% vs Boyer 2011 (25 %% allowed)" % (100 * (muR / refVal - 1))
        what += "; %+.1f %% vs Krieger-Dougherty" % (100 * (muR / kriegerDougherty(phi) - 1))
        ramp, win = schedule(d)
        state = {1: "steady", 0: "not steady at maxTime", -1: "still running: mean of the last half"}[int(r[6])]
        stopped = stopReason(d)
        if stopped and int(r[6]) == -1:
            # (a run that stopped has no steady value to pass with)
            state = "stopped before a steady window (%s): mean of the last half" % stopped[:160]
            ok = False
            what = "stopped, " + what
        failures += 0 if ok else 1
        print("%s phi %.3f: mu_r %.4f +- %.4f, %s" % ("PASS" if ok else "FAIL", phi, muR, err, what))
        lines.append(
            "| %.3f | %.4f | %.4f | %.3f | %.3f | %.3f | %.4f | %.4f | %.4f | %.4f | %.4f | %s %s | %g, %g, %.3g-%.3g s, %s |"
            % (phi, muR, err, susp, lub, cont, einstein(phi), batchelorGreen(phi), kriegerDougherty(phi),
               boyer(phi), boyerHydrodynamic(phi), "PASS" if ok else "FAIL", what, ramp, win, r[7], r[5], state))
        pts.append((phi, muR, err))

    # Power-law carrier: exponent and consistency ratio
    pl = {phi: rows for (c, phi), (d, rows) in cases.items() if c == "p" and rows}

    def exponent(r):
        return (math.log(r[1][2] / r[0][2]) / math.log(r[1][1] / r[0][1])
                if len(r) >= 2 else float("nan"))

    # (the law the closure imposes; the lubrication closure imposes none
    # beyond the far field: Boyer et al.'s whole law then)
    lawName, lawMuR = (("Boyer 2011", boyer) if closure == "lubrication"
                       else ("BoyerHydrodynamic", boyerHydrodynamic))
    if 0.0 in pl:
        r0 = pl[0.0]
        n0 = exponent(r0)
        lines += [
            "",
            "## Power-law carrier (K 0.02 Pa s^n, n 0.5; 24.35 and 97.4 rpm)",
            "",
            "The suspension's n from the two torques, its K over the carrier's from the torque ratio at",
            "each speed, against Chateau, Ovarlez & Trung (2008) with %s's mu_r and the measured" % lawName,
            "Newtonian mu_r of the table above (interpolated); nan: a speed not recorded yet; a speed",
            "still running when analysed is the mean of the last half of its steps after the ramp (*).",
            "",
            "| phi | n | n of the carrier run | K(phi)/K at 24.35 | at 97.4 | Chateau (%s's mu_r) | Chateau (measured Newtonian mu_r) |" % lawName,
            "|---|---|---|---|---|---|---|",
        ]
        for phi in sorted(pl):
            if phi == 0:
                continue
            r = pl[phi]
            n = exponent(r)
            k1 = r[0][2] / r0[0][2]
            k2 = r[1][2] / r0[1][2] if len(r) >= 2 and len(r0) >= 2 else float("nan")
            meas = np.interp(phi, [0] + [p[0] for p in pts], [1] + [p[1] for p in pts]) if pts else float("nan")
            star = "*" if any(x[6] == -1 for x in r) else ""
            lines.append("| %.2f%s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |"
                         % (phi, star, n, n0, k1, k2, chateau(phi, 0.5, lawMuR(phi)), chateau(phi, 0.5, meas)))
            print("power law phi %.2f: n %.4f (carrier run %.4f), K ratio %.4f / %.4f" % (phi, n, n0, k1, k2))

    resultsFile = os.path.join(outDir, "results-%s.md" % closure)
    open(resultsFile, "w").write("\n".join(lines) + "\n")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        p = np.linspace(0.001, 0.56, 300)
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.plot(p, einstein(p), "k:", label="Einstein")
        ax.plot(p[p < 0.3], batchelorGreen(p[p < 0.3]), "k--", label="Batchelor & Green")
        ax.plot(p, kriegerDougherty(p), "b-", label="Krieger & Dougherty (0.58)")
        ax.plot(p, [boyer(x) for x in p], "r-", label="Boyer et al. 2011")
        ax.plot(p, boyerHydrodynamic(p), "r:", label="Boyer's hydrodynamic part")
        if pts:
            a = np.array(pts)
            ax.errorbar(a[:, 0], a[:, 1], yerr=a[:, 2], fmt="o", color="g",
                        label="slurryFoam (%s closure)" % closure)
        ax.set_yscale("log")
        ax.set_xlabel("solids volume fraction phi")
        ax.set_ylabel("relative viscosity mu_r")
        ax.set_ylim(0.9, 100)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(outDir, "muR-%s.png" % closure), dpi=120)
    except ImportError:
        print("SKIP: no matplotlib, muR-%s.png not written" % closure)
    print("results:", resultsFile)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
