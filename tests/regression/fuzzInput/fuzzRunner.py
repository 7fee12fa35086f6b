"""Fuzzed bad input (fuzz.py): running the programs on a case (with the
time and memory limits) and judging their output, and preparing the
tutorials the cases are copied from (with a restart checkpoint)."""

import os
import random
import re
import resource
import shutil
import signal
import subprocess
import time

from fuzzDictReader import parse_entries, tokenize, walk
from fuzzSpec import CRASH_PATTERNS, MEMORY, SEED, TIMEOUT, TOP, TUTORIALS


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run(cmd, cwd, log):
    """(exit code or None for a hang, seconds); a signal is -N"""
    t0 = time.time()
    with open(log, "wb") as out:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL, start_new_session=True,
                             preexec_fn=limit,
                             env=dict(os.environ, PWD=os.path.abspath(cwd)))
        try:
            code = p.wait(TIMEOUT)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            code = None
    return code, time.time() - t0


def apps_for(m):
    """The programs run in turn: the first to fail must name the file.
    viscometerProperties is read by viscometerSetup and, for the speed
    schedule, by the viscometer function object: a mistake either misses
    must stop the 'sphDemFoam -checkInput' after it."""
    if m.relfile == "system/fillDict":
        return [["fillParticles"]]
    if m.relfile == "constant/viscometerProperties":
        chain = [["viscometerSetup"], ["fillParticles"],
                 ["sphDemFoam", "-checkInput"]]
        if m.entry.startswith("flowCurve"):
            # read by flowCurve after the run (it reads the dictionary
            # before it looks for the run's torques)
            chain.append(["flowCurve", "-noPlot"])
        return chain
    return [["sphDemFoam", "-checkInput"]]


def first_fatal(log):
    lines = log.splitlines()
    for k, line in enumerate(lines):
        if "FATAL" in line:
            rest = [x.strip() for x in lines[k + 1:k + 6] if x.strip()]
            return (line.strip() + " " + (rest[0] if rest else "")).strip()
    return ""


def error_part(log):
    """The output from the first error on (the banner names the case)."""
    lines = log.splitlines()
    for k, line in enumerate(lines):
        if "FATAL" in line or "ERROR" in line or "Error" in line:
            return "\n".join(lines[k:])
    for k, line in enumerate(lines):
        if line.startswith("// * * *"):
            return "\n".join(lines[k + 1:])
    return log


def names_file(text, fname):
    return re.search(r"(?<![A-Za-z0-9_])" + re.escape(fname)
                     + r"(?![A-Za-z0-9_])", text) is not None


def one_line(s, n=200):
    s = " ".join(s.split())
    return s if len(s) <= n else s[:n - 3] + "..."


def run_case(num, m, prepared, casesDir):
    rng = random.Random("%d:%d" % (SEED, num))
    d = os.path.join(casesDir, "%03d" % num)
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(prepared[m.tut]["dir"], d, symlinks=True)
    if m.restart:
        rt = prepared[m.tut]["restartTime"]
        shutil.copytree(os.path.join(prepared[m.tut]["restartDir"], rt),
                        os.path.join(d, rt))
    target = os.path.join(d, m.relfile)
    if m.h5 is not None:
        m.h5(target, rng)
    else:
        data = m.new_text(rng) if callable(m.new_text) else m.new_text
        with open(target, "wb") as f:
            f.write(data)
    with open(os.path.join(d, "mutation"), "w") as f:
        f.write(m.label() + "\n")
    ran = []
    for k, cmd in enumerate(apps_for(m)):
        app = " ".join(cmd)
        log = os.path.join(d, "log.%d.%s" % (k + 1, cmd[0]))
        code, secs = run(cmd, d, log)
        text = open(log, "rb").read().decode("utf-8", "replace")
        where = "see %s" % log
        after = (" (after %s)" % ", ".join(ran)) if ran else ""
        crash = [c for c in CRASH_PATTERNS if c in text]
        if code is None:
            return False, line(num, m, "hang: %s%s still running after %d s;"
                               " %s" % (app, after, TIMEOUT, where)), \
                "(no output after %d s)" % TIMEOUT
        if code < 0 or code >= 128 or crash:
            sig = ("signal %d" % -code) if code < 0 else "exit %d" % code
            what = first_fatal(text) or text[-300:]
            return False, line(num, m, "crash (%s%s) in %s%s: %s; %s" % (
                sig, (", '" + crash[0] + "'") if crash else "", app, after,
                one_line(what), where)), one_line(what, 300)
        if code != 0 and cmd[0] == "flowCurve" \
                and "postProcessing/viscometer" in error_part(text):
            ran.append(cmd[0] + " (up to the torques of the run)")
            break
        if code != 0:
            fatal = first_fatal(text)
            if not names_file(error_part(text), m.fname):
                return False, line(num, m, "the error does not name %s: %s;"
                                   " %s" % (m.fname, one_line(
                                       fatal or error_part(text)[-300:]),
                                       where)), one_line(fatal, 300)
            return True, line(num, m, "%s%s stops naming %s (exit %d)"
                              % (app, after, m.fname, code)), ""
        ran.append(cmd[0])
    return False, line(num, m, "accepted: %s exited 0; see %s" % (
        ", ".join(ran), d)), "(accepted)"


def line(num, m, why):
    return "fuzz %03d %s -> %s" % (num, m.label(), why)


def sh(cmd, cwd, log):
    code, _ = run(cmd, cwd, log)
    return code == 0


def prepare(out):
    """Each tutorial copied, prepared as its Allrun does and checked intact;
    a restart checkpoint two steps on.  Returns {tut: info} and results."""
    prepared, results = {}, []
    for tut, src in TUTORIALS:
        base = os.path.join(out, "prepared", tut)
        shutil.rmtree(base, ignore_errors=True)
        shutil.copytree(os.path.join(TOP, src), base, symlinks=True)
        for junk in ("Allrun", "Allclean", "case.foam"):
            if os.path.exists(os.path.join(base, junk)):
                os.remove(os.path.join(base, junk))
        steps = []
        if os.path.exists(os.path.join(base, "constant/viscometerProperties")):
            steps.append(["viscometerSetup"])
        steps += [["fillParticles"], ["sphDemFoam", "-checkInput"]]
        ok = True
        logs = os.path.join(out, "prepared", "logs")
        os.makedirs(logs, exist_ok=True)
        for cmd in steps:
            log = os.path.join(logs, "%s.%s" % (tut, cmd[0]))
            if sh(cmd, base, log):
                continue
            text = open(log, errors="replace").read()
            results.append((False, "fuzz prepare %s: %s fails on the unmodified"
                            " tutorial: %s; see %s" % (
                                tut, " ".join(cmd), one_line(first_fatal(text)),
                                log), one_line(first_fatal(text), 300)))
            if cmd[0] == "viscometerSetup" and workaround_setup(base, log):
                continue
            ok = False
            break
        if not ok:
            results.append((None, "fuzz %s: the tutorial could not be "
                            "prepared" % tut, ""))
            continue
        # a restart checkpoint: two steps on, beside the case
        rdir = os.path.join(out, "prepared", tut + ".restart")
        shutil.rmtree(rdir, ignore_errors=True)
        shutil.copytree(base, rdir, symlinks=True)
        dt = control_value(base, "deltaT")
        restartTime = None
        if sh(["sphDemFoam", "-endTime", repr(2 * dt)], rdir,
              os.path.join(logs, tut + ".restart.sphDemFoam")):
            times = [x for x in os.listdir(rdir) if is_time(x) and x != "0"]
            if times:
                restartTime = max(times, key=float)
        for junk in ("VTK", "postProcessing"):
            shutil.rmtree(os.path.join(base, junk), ignore_errors=True)
        prepared[tut] = dict(dir=base, restartDir=rdir, restartTime=restartTime,
                             sets=particle_sets(base))
    return prepared, results


def workaround_setup(base, log):
    """viscometerSetup with the dictionaries that include its output set
    aside (they cannot be read before it ran)."""
    aside = base + ".aside"
    shutil.rmtree(aside, ignore_errors=True)
    os.makedirs(aside)
    moved = []
    for rel in ("constant/sphDemProperties", "constant/sphProperties",
                "system/fillDict"):
        if os.path.exists(os.path.join(base, rel)):
            shutil.move(os.path.join(base, rel), os.path.join(aside, rel.replace("/", "_")))
            moved.append(rel)
    ok = sh(["viscometerSetup"], base, log + ".workaround")
    for rel in moved:
        shutil.move(os.path.join(aside, rel.replace("/", "_")), os.path.join(base, rel))
    shutil.rmtree(aside, ignore_errors=True)
    return ok


def is_time(x):
    try:
        float(x)
        return True
    except ValueError:
        return False


def control_value(case, key):
    text = open(os.path.join(case, "system/controlDict")).read()
    m = re.search(r"^\s*%s\s+([^;\s]+)\s*;" % key, text, re.M)
    return float(m.group(1))


def particle_sets(case):
    text = open(os.path.join(case, "constant/sphDemProperties")).read()
    toks = tokenize(text)
    entries = parse_entries(toks, 0, len(toks), "", [])
    sets = {}
    for e in walk(entries):
        if e.path.startswith("particleSets/") and e.path.count("/") == 2 \
                and e.key == "model" and e.vtoks:
            sets[e.path.split("/")[1]] = e.vtoks[0].val
    return sets


def fluid_set(case):
    p = os.path.join(case, "constant/couplingProperties")
    if not os.path.exists(p):
        return None
    m = re.search(r"^\s*fluid\s+(\w+)\s*;", open(p).read(), re.M)
    return m.group(1) if m else None
