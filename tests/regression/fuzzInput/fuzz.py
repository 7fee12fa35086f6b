#!/usr/bin/python3
"""Fuzzed bad input for slurryFoam (tests/regression/fuzzInput/check).

Usage: fuzz.py <outputDir> [-all] [-n N] [-j J] [-tut NAME]

Copies four tutorials into <outputDir>/prepared and prepares each once the
way its Allrun does (viscometerSetup, fillParticles; sphDemFoam -checkInput
must pass on it), plus a two-step run for a restart checkpoint.  Then makes
NCASES broken copies, each with one breakage drawn with a fixed seed (a
kind, a file of the tutorial, an entry of it, a variant): an entry missing,
misspelt, of the wrong type, out of range, nan/inf or given twice; a brace,
bracket or semicolon missing; a file empty or of random bytes; a checkpoint
(0/particles.h5 or the restart's) truncated, with bytes flipped inside a
dataset, a dataset or set removed, a wrong time (or version, format, size)
attribute.  The program that reads the broken file must exit non-zero and
name the file (its basename) in its error, within TIMEOUT seconds and
without a crash (a signal, exit code >= 128, or a crash message such as
'new cannot satisfy memory request': each run may use MEMORY bytes of
address space).  The programs:
  - system/fillDict: fillParticles
  - constant/viscometerProperties: viscometerSetup, then (when it passes)
    fillParticles and sphDemFoam -checkInput, whose viscometer function
    object reads the speed schedule; flowCurve too for the flowCurve
    sub-dictionary (it reads the dictionary before the run's torques)
  - everything else: sphDemFoam -checkInput
On stdout: a FAIL line per case that fails and one summary PASS line
with the counts (FAIL if fewer than 100 cases ran), so that tests/Alltest
counts the check as one result; every case's PASS/FAIL line goes to
<outputDir>/results.txt.

Every mutation is meant to be invalid for certain: the table SPEC
(fuzzSpec.py) says, per dictionary entry, whether it is required, its
type and which values are out of range; entries without a row are left
alone (only the whole-file breakage reaches them).  A mutation the
program accepts is a FAIL naming the file, the entry and the mutation.

-all runs every candidate mutation instead of a sample (to review SPEC),
-n N samples N, -j J runs J at a time, -tut NAME takes one tutorial only.
The cases are <outputDir>/cases/NNN (the file 'mutation' says what was
broken, log.* the output); those that pass are removed unless FUZZ_KEEP
is set.  <outputDir>/failures.txt lists the failures with their first
FOAM FATAL line.

The modules beside this file:
  fuzzSpec.py           the settings (seed, number of cases, limits), the
                        table SPEC of the dictionary entries and their bad
                        values, the Mutation a case applies
  fuzzDictReader.py     a reader of OpenFOAM dictionaries keeping the text
                        positions
  fuzzDictMutations.py  the candidate mutations of a dictionary file
  fuzzCheckpoint.py     the candidate mutations of a checkpoint (h5py)
  fuzzRunner.py         preparing the tutorials, running and judging a case
This file draws the sample of cases and runs them.
"""

import os
import random
import shutil
import sys
import time
from concurrent.futures import ThreadPoolExecutor

# the modules beside this one, without a __pycache__ in the source tree
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from fuzzCheckpoint import h5_candidates                        # noqa: E402
from fuzzDictMutations import known_words, text_candidates      # noqa: E402
from fuzzRunner import fluid_set, prepare, run_case             # noqa: E402
from fuzzSpec import (CHECKPOINT, DICT_FILES, JOBS, KINDS,      # noqa: E402
                      NCASES, SEED, TUTORIALS)


def candidates(prepared, known):
    """{tut: {kind: {file: [mutation]}}}"""
    out = {}
    for tut, _ in TUTORIALS:
        if tut not in prepared:
            continue
        info = prepared[tut]
        byKind = {}
        cands = []
        for rel in DICT_FILES:
            p = os.path.join(info["dir"], rel)
            if os.path.exists(p):
                cands += text_candidates(tut, rel, open(p).read(), known)
        coupled = fluid_set(info["dir"])
        # (without h5py the checkpoint kinds are dropped: no candidates)
        withH5 = any(k.startswith("h5") for k in KINDS)
        if withH5:
            cands += h5_candidates(tut, CHECKPOINT,
                                   os.path.join(info["dir"], CHECKPOINT),
                                   info["sets"], False, coupled)
        if withH5 and info["restartTime"]:
            rel = info["restartTime"] + "/particles.h5"
            cands += h5_candidates(tut, rel,
                                   os.path.join(info["restartDir"], rel),
                                   info["sets"], True, coupled)
        seen = set()
        for m in cands:
            key = (m.relfile, m.entry, m.what)
            if key in seen:
                continue
            seen.add(key)
            byKind.setdefault(m.kind, {}).setdefault(m.relfile, []).append(m)
        out[tut] = byKind
    return out


def sample(cands, n, rng):
    """Round after round, each tutorial and kind once in a shuffled order:
    a random file with that kind left, a random entry of it, a random
    mutation of that entry."""
    chosen = []
    combos = [(t, k) for t in sorted(cands) for k in KINDS]
    while len(chosen) < n:
        rng.shuffle(combos)
        progress = False
        for tut, kind in combos:
            files = cands[tut].get(kind, {})
            left = sorted(f for f in files if files[f])
            if not left:
                continue
            f = rng.choice(left)
            entry = rng.choice(sorted({x.entry for x in files[f]}))
            which = [k for k, x in enumerate(files[f]) if x.entry == entry]
            m = files[f].pop(rng.choice(which))
            chosen.append(m)
            progress = True
            if len(chosen) == n:
                break
        if not progress:
            break
    return chosen


def main(argv):
    args = list(argv[1:])
    allCases = "-all" in args
    n, jobs = NCASES, JOBS
    if "-n" in args:
        n = int(args[args.index("-n") + 1])
    if "-j" in args:
        jobs = int(args[args.index("-j") + 1])
    if "-tut" in args:
        keep = args[args.index("-tut") + 1]
        TUTORIALS[:] = [t for t in TUTORIALS if t[0] == keep]
        del args[args.index("-tut"):args.index("-tut") + 2]
    out = os.path.abspath([a for a in args if not a.startswith("-")
                           and not a.isdigit()][0])
    os.makedirs(out, exist_ok=True)
    t0 = time.time()

    try:
        import h5py  # noqa: F401
    except ImportError:
        print("SKIP fuzzInput: checkpoint mutations need h5py for %s"
              % sys.executable)
        KINDS[:] = [k for k in KINDS if not k.startswith("h5")]

    prepared, results = prepare(out)
    for ok, line, _ in results:
        print(("FAIL " if ok is False else "SKIP ") + line, flush=True)
    known = known_words()
    cands = candidates(prepared, known)
    if allCases:
        chosen = [m for tut in sorted(cands) for k in KINDS
                  for f in sorted(cands[tut].get(k, {}))
                  for m in cands[tut][k][f]]
    else:
        chosen = sample(cands, n, random.Random(SEED))

    casesDir = os.path.join(out, "cases")
    shutil.rmtree(casesDir, ignore_errors=True)
    os.makedirs(casesDir)
    resultsFile = os.path.join(out, "results.txt")
    with ThreadPoolExecutor(max_workers=jobs) as pool, \
            open(resultsFile, "w") as res:
        futures = [pool.submit(run_case, k + 1, m, prepared, casesDir)
                   for k, m in enumerate(chosen)]
        outcomes = []
        for fut in futures:
            ok, line, fatal = fut.result()
            result = ("PASS " if ok else "FAIL ") + line
            res.write(result + "\n")
            res.flush()
            if not ok:
                print(result, flush=True)
            outcomes.append((ok, line, fatal))
            if ok and not os.environ.get("FUZZ_KEEP"):
                shutil.rmtree(os.path.join(casesDir, line.split()[1]),
                              ignore_errors=True)

    nFail = sum(1 for ok, _, _ in outcomes if not ok)
    kinds = sorted({m.kind for m in chosen})
    summary = ("fuzzInput: %d bad inputs (seed %d, %d kinds, %d tutorials) "
               "in %.0f s: %d stopped as required, %d failed; each case's "
               "result in %s"
               % (len(chosen), SEED, len(kinds), len(cands),
                  time.time() - t0, len(chosen) - nFail, nFail, resultsFile))
    if len(chosen) >= 100 or allCases:
        print("PASS " + summary)
    else:
        print("FAIL " + summary + " (fewer than 100 cases)")
    with open(os.path.join(out, "failures.txt"), "w") as f:
        for ok, line, fatal in list(results) + outcomes:
            if ok is False:
                f.write(line + "\n    " + (fatal or "(no FOAM FATAL line)")
                        + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
