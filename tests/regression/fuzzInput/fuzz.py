#!/usr/bin/python3
"""Fuzzed bad input for slurryFoam (tests/regression/fuzzInput/check).

Usage: fuzz.py <outputDir> [-all] [-n N] [-j J]

Copies four tutorials into <outputDir>/prepared, prepares each once the
way its Allrun does (viscometerSetup, fillParticles) plus a short run for a
restart checkpoint, then makes NCASES broken copies, each with one
breakage drawn with a fixed seed: a dictionary entry missing, misspelt, of
the wrong type, out of range, nan/inf or given twice; a brace, bracket or
semicolon missing; a file empty or of random bytes; a checkpoint truncated,
with bytes flipped in a dataset, a dataset or set removed or a wrong time
attribute.  The program that reads the broken file must stop with a
non-zero exit, name the file (its basename) in its error, within TIMEOUT
seconds and without a crash.  One PASS/FAIL line per case, then a summary.

Every mutation is meant to be invalid for certain: the table SPEC below
says, per dictionary entry, whether it is required, its type and which
values are out of range; entries without a row are never changed (only
broken as text, with a brace or a semicolon).  A mutation the program
accepts is a FAIL naming the file, the entry and the mutation.

-all runs every candidate mutation instead of a sample (to review SPEC).
"""

import fnmatch
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

SEED = 20261225
NCASES = 200        # at least 100
TIMEOUT = 30        # [s] per case: longer is a hang
JOBS = 2            # cases run at a time (a 2-core machine)
MEMORY = 4 << 30    # address-space limit of each run [bytes]

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))

TUTORIALS = [
    ("bouncingGrains", "tutorials/particles/bouncingGrains"),
    ("settlingSphere", "tutorials/coupling/settlingSphere"),
    ("settlingBed", "tutorials/dem/settlingBed"),
    ("powerLawLiquid", "tutorials/viscometer/powerLawLiquid"),
]

# The files a user writes (viscometerGeometry is viscometerSetup's output)
DICT_FILES = [
    "constant/sphDemProperties", "constant/sphProperties",
    "constant/demProperties", "constant/couplingProperties",
    "constant/rheologyProperties", "constant/viscometerProperties",
    "system/controlDict", "system/fillDict",
]

CHECKPOINT = "0/particles.h5"

KINDS = [
    "missing", "misspelt", "wrongType", "outOfRange", "nanInf",
    "missingBrace", "missingSemicolon", "emptyFile", "binary", "duplicate",
    "h5Truncated", "h5Flipped", "h5Removed", "h5Time",
]

CRASH_PATTERNS = [
    "Segmentation fault", "Aborted", "new cannot satisfy memory request",
    "terminate called", "core dumped", "double free", "stack smashing",
    "sigSegv", "sigFpe", "sigBus", "sigAbrt",
]


# --------------------------------------------------------------------------
# The entries of the tutorials' dictionaries
#
# (file, path pattern, tutorials or None for all) -> properties
#   t       scalar label word bool vector wordlist numlist dict skip
#   req     a missing entry is an error
#   spell   a misspelt keyword is an error (default: the dictionaries of
#           slurryFoam refuse unknown entries; controlDict (OpenFOAM's)
#           and user-chosen names only when required)
#   name    the keyword is a name the user chooses (a wall, a region)
#   bad     out-of-range values (strings as written)
#   words   the valid words of a word entry (another word is out of range)
#   ref     a word entry naming something defined elsewhere (any other
#           word is out of range)
#   invert  for max: the entry whose value swapped with this one is bad
#   nonzero a vector that must not be (0 0 0)
# --------------------------------------------------------------------------

S, L, W, B, V, WL, NL, D, SKIP = (
    "scalar", "label", "word", "bool", "vector", "wordlist", "numlist",
    "dict", "skip")

NEG = "-"           # bad value: the original with a minus sign
SPEC = [
    # ---- every file
    ("*", "FoamFile", None, dict(t=SKIP)),
    ("*", "FoamFile/*", None, dict(t=SKIP)),

    # ---- constant/sphDemProperties
    ("sphDemProperties", "dimension", None,
        dict(t=L, req=True, bad=["0", "1", "4", "-3"])),
    ("sphDemProperties", "domain", None, dict(t=D, req=True)),
    ("sphDemProperties", "domain/min", None, dict(t=V, req=True)),
    ("sphDemProperties", "domain/max", None,
        dict(t=V, req=True, invert="domain/min")),
    ("sphDemProperties", "domain/periodic", None,
        dict(t=WL, words=["x", "y", "z"])),
    ("sphDemProperties", "gravity", None, dict(t=V, req=True)),
    ("sphDemProperties", "sortInterval", None, dict(t=L, bad=["-1", "-50"])),
    ("sphDemProperties", "particleSets", None, dict(t=D, req=True)),
    ("sphDemProperties", "particleSets/*", None,
        dict(t=D, req=True, name=True, spell=True)),
    ("sphDemProperties", "particleSets/*/model", None,
        dict(t=W, req=True, words=["sph", "dem", "ballistic"])),
    ("sphDemProperties", "particleSets/*/ballisticCoeffs", None,
        dict(t=D, req=True)),
    ("sphDemProperties", "particleSets/*/ballisticCoeffs/wallRestitution",
        None, dict(t=S, bad=["1.5", "-0.8"])),
    ("sphDemProperties", "particleSets/*/ballisticCoeffs/neighbourRadius",
        None, dict(t=S, bad=[NEG, "0"])),

    # ---- constant/sphProperties
    ("sphProperties", "kernel", None,
        dict(t=W, req=True, words=["wendlandC2", "wendlandC4", "cubicSpline"])),
    ("sphProperties", "particleSpacing", None,
        dict(t=S, req=True, bad=[NEG, "0", "1e-8", "1e-300", "1e300"])),
    ("sphProperties", "hByDx", None,
        dict(t=S, req=True, bad=[NEG, "0", "1e-300", "1e300"])),
    ("sphProperties", "referenceDensity", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("sphProperties", "speedOfSound", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("sphProperties", "referenceVelocity", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("sphProperties", "backgroundPressure", None, dict(t=S)),
    ("sphProperties", "viscousTerm", None,
        dict(t=W, req=True, words=["monaghanCleary", "morris"])),
    ("sphProperties", "hydrostaticSurface", None, dict(t=V)),
    ("sphProperties", "walls", None, dict(t=D)),
    ("sphProperties", "walls/*", None, dict(t=D, name=True)),
    ("sphProperties", "walls/*/type", None,
        dict(t=W, req=True, words=["plane", "cylinder"])),
    ("sphProperties", "walls/*/point", None, dict(t=V, req=True)),
    ("sphProperties", "walls/*/normal", None,
        dict(t=V, req=True, nonzero=True)),

    # ---- constant/rheologyProperties
    ("rheologyProperties", "rheologyModel", None,
        dict(t=W, req=True, words=["Newtonian", "powerLaw",
             "BinghamPapanastasiou", "HerschelBulkley", "Cross",
             "CarreauYasuda", "Casson", "concentrationTable"])),
    ("rheologyProperties", "NewtonianCoeffs", None, dict(t=D, req=True)),
    ("rheologyProperties", "NewtonianCoeffs/mu", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("rheologyProperties", "powerLawCoeffs", None, dict(t=D, req=True)),
    ("rheologyProperties", "powerLawCoeffs/K", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("rheologyProperties", "powerLawCoeffs/n", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("rheologyProperties", "powerLawCoeffs/gammaDotMin", None,
        dict(t=S, bad=[NEG])),

    # ---- constant/couplingProperties
    ("couplingProperties", "coupling", None,
        dict(t=W, req=True, words=["none", "oneWay", "twoWay"])),
    ("couplingProperties", "fluid", None, dict(t=W, req=True, ref=True)),
    ("couplingProperties", "solids", None, dict(t=W, req=True, ref=True)),
    ("couplingProperties", "dragModel", None,
        dict(t=W, req=True,
             words=["DiFelice", "ErgunWenYu", "Beetstra", "Stokes"])),
    ("couplingProperties", "depth", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("couplingProperties", "fluidFraction", None, dict(t=D, req=True)),
    ("couplingProperties", "fluidFraction/kernel", None,
        dict(t=W, req=True, words=["wendlandC2", "wendlandC4", "cubicSpline"])),
    ("couplingProperties", "fluidFraction/hByD", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("couplingProperties", "fluidFraction/epsMin", None,
        dict(t=S, bad=["-0.3", "1.5"])),
    ("couplingProperties", "suspensionStress", None, dict(t=D)),
    ("couplingProperties", "suspensionStress/relativeViscosity", None,
        dict(t=W, words=["none", "Einstein", "KriegerDougherty",
                         "BoyerHydrodynamic"])),

    # ---- constant/demProperties
    ("demProperties", "normalModel", None,
        dict(t=W, req=True, words=["hertz"])),
    ("demProperties", "tangentialModel", None,
        dict(t=W, req=True, words=["mindlin", "none"])),
    ("demProperties", "dampingModel", None,
        dict(t=W, req=True, words=["viscoelastic", "none"])),
    ("demProperties", "rollingModel", None,
        dict(t=W, req=True, words=["epsd", "constantTorque", "none"])),
    ("demProperties", "allowAttraction", None, dict(t=B)),
    ("demProperties", "materials", None, dict(t=D, req=True)),
    # the materials are named by the sets and walls: each is needed
    ("demProperties", "materials/*", None,
        dict(t=D, req=True, name=True, spell=True)),
    ("demProperties", "materials/quartz/density", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("demProperties", "materials/*/youngsModulus", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("demProperties", "materials/*/poissonsRatio", None,
        dict(t=S, req=True, bad=["0.7", "-1.5"])),
    ("demProperties", "interactions", None, dict(t=D, req=True)),
    ("demProperties", "interactions/default", None, dict(t=D, req=True)),
    ("demProperties", "interactions/(quartz steel)", None, dict(t=D)),
    ("demProperties", "interactions/*/restitution", None,
        dict(t=S, req=True, bad=["1.5", "-0.3"])),
    ("demProperties", "interactions/*/friction", None,
        dict(t=S, req=True, bad=[NEG])),
    ("demProperties", "interactions/*/rollingFriction", None,
        dict(t=S, req=True, bad=[NEG])),
    # the defaults of a set: a misspelt set name names no set
    ("demProperties", "grain", None, dict(t=D, name=True, spell=True)),
    ("demProperties", "grains", None, dict(t=D, name=True, spell=True)),
    ("demProperties", "grain*/material", None, dict(t=W, ref=True)),
    ("demProperties", "grain*/radius", None,
        dict(t=S, bad=[NEG, "0", "1e-300", "1e300"])),
    ("demProperties", "subSteps", None, dict(t=L, bad=["0", "-10"])),
    ("demProperties", "wallLoads", None, dict(t=D)),
    ("demProperties", "wallLoads/writeInterval", None,
        dict(t=L, bad=["0", NEG])),
    ("demProperties", "walls", None, dict(t=D)),
    ("demProperties", "walls/*", None, dict(t=D, name=True)),
    ("demProperties", "walls/*/type", None,
        dict(t=W, req=True, words=["plane", "cylinder", "triSurface"])),
    ("demProperties", "walls/*/point", None, dict(t=V, req=True)),
    ("demProperties", "walls/*/normal", None,
        dict(t=V, req=True, nonzero=True)),
    ("demProperties", "walls/*/material", None,
        dict(t=W, req=True, ref=True)),

    # ---- system/controlDict (OpenFOAM's: unknown entries are ignored)
    ("controlDict", "application", None, dict(t=SKIP)),
    ("controlDict", "startTime", None, dict(t=SKIP)),
    ("controlDict", "startFrom", None,
        dict(t=W, words=["firstTime", "startTime", "latestTime"])),
    ("controlDict", "stopAt", None,
        dict(t=W, words=["endTime", "writeNow", "noWriteNow", "nextWrite"])),
    ("controlDict", "endTime", None, dict(t=S, req=True, bad=[NEG])),
    ("controlDict", "deltaT", None, dict(t=S, req=True, bad=[NEG, "0"])),
    ("controlDict", "adjustTimeStep", None, dict(t=B)),
    ("controlDict", "maxDeltaT", None, dict(t=S, req=True, bad=[NEG, "0"])),
    ("controlDict", "writeControl", None,
        dict(t=W, words=["timeStep", "runTime", "adjustableRunTime",
                         "clockTime", "cpuTime"])),
    ("controlDict", "writeInterval", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("controlDict", "writeFormat", None, dict(t=W, words=["ascii", "binary"])),
    ("controlDict", "writePrecision", None, dict(t=L, bad=["-3", "-8"])),
    ("controlDict", "timePrecision", None, dict(t=L, bad=["-1", "-6"])),
    ("controlDict", "runTimeModifiable", None, dict(t=B)),
    ("controlDict", "functions", None, dict(t=D)),
    ("controlDict", "functions/*", None, dict(t=D, name=True)),
    ("controlDict", "functions/*/type", None,
        dict(t=W, req=True, words=["viscometer"])),
    ("controlDict", "functions/*/libs", None, dict(t=SKIP)),

    # ---- system/fillDict
    ("fillDict", "particleSets", None, dict(t=D, req=True)),
    ("fillDict", "particleSets/*", None, dict(t=D, name=True)),
    ("fillDict", "particleSets/*/regions", None, dict(t=D, req=True)),
    ("fillDict", "particleSets/*/regions/*", None, dict(t=D, name=True)),
    ("fillDict", "particleSets/*/regions/*/type", None,
        dict(t=W, req=True, words=["box", "annulus"])),
    ("fillDict", "particleSets/*/regions/*/min", None, dict(t=V, req=True)),
    ("fillDict", "particleSets/*/regions/*/max", None,
        dict(t=V, req=True, invert="min")),
    ("fillDict", "particleSets/*/regions/*/spacing", None,
        dict(t=S, req=True, bad=[NEG, "0", "1e-7", "1e-300"])),
    ("fillDict", "particleSets/*/velocity", None, dict(t=V, req=True)),
    ("fillDict", "particleSets/*/velocityJitter", None, dict(t=S, bad=[NEG])),
    ("fillDict", "particleSets/*/seed", None, dict(t=L)),

    # ---- constant/viscometerProperties
    ("viscometerProperties", "scene", None,
        dict(t=W, req=True,
             words=["annulus2D", "slab3D", "sector3D", "cupAndBob3D"])),
    ("viscometerProperties", "innerRadius", None,
        dict(t=S, bad=[NEG, "0", "1e300"])),
    ("viscometerProperties", "outerRadius", None,
        dict(t=S, bad=[NEG, "0", "0.01", "1e-300"])),
    ("viscometerProperties", "length", None, dict(t=S, bad=[NEG, "0"])),
    ("viscometerProperties", "resolution", None,
        dict(t=L, bad=["0", "-8", "1", "100000"])),
    ("viscometerProperties", "speeds", None,
        dict(t=NL, bad=["()", "(3.5 -6.76 13.05)", "(0 350)"])),
    ("viscometerProperties", "rampTime", None, dict(t=S, req=True, bad=[NEG])),
    ("viscometerProperties", "steadyState", None, dict(t=D, req=True)),
    ("viscometerProperties", "steadyState/window", None,
        dict(t=S, bad=[NEG, "0"])),
    ("viscometerProperties", "steadyState/windowFactor", None,
        dict(t=S, bad=[NEG])),
    ("viscometerProperties", "steadyState/tolerance", None,
        dict(t=S, bad=[NEG])),
    ("viscometerProperties", "steadyState/maxTime", None,
        dict(t=S, bad=[NEG, "0"])),
    ("viscometerProperties", "flowCurve", None, dict(t=D)),
    ("viscometerProperties", "flowCurve/shearRate", None,
        dict(t=W, words=["krieger", "newtonian"])),
    ("viscometerProperties", "flowCurve/reference", None, dict(t=D)),
    ("viscometerProperties", "flowCurve/reference/K", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
    ("viscometerProperties", "flowCurve/reference/n", None,
        dict(t=S, req=True, bad=[NEG, "0"])),
]

# Per tutorial: an entry required only there
REQUIRED_IN = {
    # sphProperties: c0 from one of the two
    ("settlingSphere", "sphProperties", "speedOfSound"): True,
    ("powerLawLiquid", "sphProperties", "referenceVelocity"): True,
    # maxDeltaT caps an adjustable step
    ("bouncingGrains", "controlDict", "maxDeltaT"): False,
    ("settlingBed", "controlDict", "maxDeltaT"): False,
}


def spec_for(fname, path, tut):
    for f, pat, tuts, props in SPEC:
        if (f == "*" or f == fname) and fnmatch.fnmatchcase(path, pat) \
           and (tuts is None or tut in tuts):
            p = dict(props)
            key = (tut, fname, path)
            if key in REQUIRED_IN:
                p["req"] = REQUIRED_IN[key]
            return p
    return None


# --------------------------------------------------------------------------
# A small reader of OpenFOAM dictionaries that keeps the text positions
# --------------------------------------------------------------------------

NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")
PUNCT = "{}();[]"


class Tok:
    __slots__ = ("kind", "val", "s", "e")

    def __init__(self, kind, val, s, e):
        self.kind, self.val, self.s, self.e = kind, val, s, e

    def __repr__(self):
        return "%s:%r" % (self.kind, self.val)


def tokenize(text):
    toks, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            toks.append(Tok("str", text[i:j + 1], i, j + 1))
            i = j + 1
        elif c in PUNCT:
            toks.append(Tok("punct", c, i, i + 1))
            i += 1
        else:
            j = i
            while j < n and not text[j].isspace() and text[j] not in PUNCT \
                    and text[j] != '"' and not text.startswith("//", j) \
                    and not text.startswith("/*", j):
                j += 1
            w = text[i:j]
            toks.append(Tok("num" if NUMBER.match(w) else "word", w, i, j))
            i = j
    return toks


class Entry:
    def __init__(self, key, kind, path, ktok):
        self.key, self.kind, self.path, self.ktok = key, kind, path, ktok
        self.start = ktok.s     # of the whole entry
        self.end = None         # after its ';' or '}'
        self.vtoks = []         # a primitive entry's value
        self.semi = None        # its ';'
        self.children = []
        self.open = self.close = None   # a dictionary's braces
        self.inList = False     # a (key {dict}) element of a list

    def __repr__(self):
        return "Entry(%s, %s)" % (self.path, self.kind)


def is_punct(t, c):
    return t is not None and t.kind == "punct" and t.val == c


def parse_entries(toks, i, stop, prefix, out):
    """Entries of toks[i:stop] (a dictionary's body) appended to out."""
    while i < stop:
        t = toks[i]
        if t.kind == "punct" and t.val == ";":
            i += 1
            continue
        if t.kind == "word" and t.val.startswith("#"):
            e = Entry(t.val, "directive", prefix + t.val, t)
            j = i + 1
            if j < stop and is_punct(toks[j], "("):
                j = match(toks, j) + 1
            elif j < stop:
                j += 1
            e.end = toks[j - 1].e
            out.append(e)
            i = j
            continue
        if t.kind == "punct":
            raise ValueError("unexpected %r at %d" % (t.val, t.s))
        path = prefix + t.val
        if i + 1 < stop and is_punct(toks[i + 1], "{"):
            e = Entry(t.val, "dict", path, t)
            close = match(toks, i + 1)
            e.open, e.close = toks[i + 1], toks[close]
            parse_entries(toks, i + 2, close, path + "/", e.children)
            e.end = toks[close].e
            out.append(e)
            i = close + 1
            continue
        e = Entry(t.val, "macro" if t.val.startswith("$") else "prim", path, t)
        j = i + 1
        while j < stop and not is_punct(toks[j], ";"):
            if is_punct(toks[j], "(") or is_punct(toks[j], "{"):
                j = match(toks, j)
            j += 1
        e.vtoks = toks[i + 1:j]
        if j < stop:
            e.semi = toks[j]
            e.end = toks[j].e
        else:
            e.end = toks[j - 1].e
        # a list of (key {dict}) elements: interactions
        if e.vtoks and is_punct(e.vtoks[0], "(") \
                and any(is_punct(v, "{") for v in e.vtoks):
            parse_list_dicts(toks, i + 2, j - 1, path + "/", e.children)
        out.append(e)
        i = j + 1
    return out


def parse_list_dicts(toks, i, stop, prefix, out):
    while i < stop:
        t = toks[i]
        if is_punct(t, "("):
            k = match(toks, i)
            key = "(" + " ".join(x.val for x in toks[i + 1:k]) + ")"
            nxt = k + 1
        else:
            key, nxt = t.val, i + 1
        if nxt >= stop or not is_punct(toks[nxt], "{"):
            return
        e = Entry(key, "dict", prefix + key, t)
        close = match(toks, nxt)
        e.open, e.close = toks[nxt], toks[close]
        e.inList = True
        parse_entries(toks, nxt + 1, close, prefix + key + "/", e.children)
        e.end = toks[close].e
        out.append(e)
        i = close + 1


def match(toks, i):
    """Index of the bracket closing toks[i]."""
    pairs = {"(": ")", "{": "}", "[": "]"}
    stack = [pairs[toks[i].val]]
    j = i + 1
    while j < len(toks):
        v = toks[j]
        if v.kind == "punct":
            if v.val in pairs:
                stack.append(pairs[v.val])
            elif v.val in ")}]":
                if v.val != stack[-1]:
                    raise ValueError("unbalanced %r at %d" % (v.val, v.s))
                stack.pop()
                if not stack:
                    return j
        j += 1
    raise ValueError("unclosed %r at %d" % (toks[i].val, toks[i].s))


def walk(entries):
    for e in entries:
        yield e
        yield from walk(e.children)


def value_kind(vtoks):
    if len(vtoks) == 1:
        v = vtoks[0]
        if v.val.startswith("$"):
            return "macro"
        return {"num": "num", "word": "word", "str": "str"}.get(v.kind, "?")
    if len(vtoks) >= 2 and is_punct(vtoks[0], "(") and is_punct(vtoks[-1], ")"):
        inner = vtoks[1:-1]
        if all(v.kind == "num" for v in inner):
            return "vector" if len(inner) == 3 else "numlist"
        if all(v.kind == "word" for v in inner):
            return "wordlist"
    return "complex"


# --------------------------------------------------------------------------
# Candidate mutations
# --------------------------------------------------------------------------

class Mutation:
    """One bad input: the file broken, how, and the program that reads it."""

    def __init__(self, tut, relfile, kind, entry, what, new_text=None,
                 h5=None, restart=False):
        self.tut, self.relfile, self.kind = tut, relfile, kind
        self.entry, self.what = entry, what
        self.new_text = new_text        # bytes for the file, or a callable
        self.h5 = h5                    # callable(path, rng) editing it
        self.restart = restart          # the broken file is a restart's
        self.fname = os.path.basename(relfile)

    def label(self):
        where = self.relfile + (" " + self.entry if self.entry else "")
        return "%s %s: %s" % (self.tut, where, self.what)


def known_words():
    """Every identifier of the tutorials, docs and sources: a misspelling
    must be none of them (else it may be a valid different keyword)."""
    words = set()
    roots = [os.path.join(TOP, d) for d in ("tutorials", "doc", "etc/caseDicts")]
    for root in roots:
        for dirpath, _, files in os.walk(root):
            for f in files:
                try:
                    txt = open(os.path.join(dirpath, f), errors="replace").read()
                except OSError:
                    continue
                words.update(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", txt))
    for dirpath, _, files in os.walk(os.path.join(TOP, "src")):
        for f in files:
            if f.endswith((".C", ".H")):
                txt = open(os.path.join(dirpath, f), errors="replace").read()
                words.update(re.findall(r'"([A-Za-z_][A-Za-z0-9_]*)"', txt))
    return words


def misspellings(key, known):
    out = []
    for i in range(1, len(key)):                        # drop a letter
        out.append(key[:i] + key[i + 1:])
    for i in range(1, len(key) - 1):                    # swap two
        if key[i] != key[i + 1]:
            out.append(key[:i] + key[i + 1] + key[i] + key[i + 2:])
    for i in range(1, len(key)):                        # double one
        out.append(key[:i] + key[i] + key[i:])
    vowels = "aeiou"
    for i in range(1, len(key)):                        # another vowel
        if key[i] in vowels:
            for v in vowels:
                if v != key[i]:
                    out.append(key[:i] + v + key[i + 1:])
    seen, good = set(), []
    for m in out:
        if m != key and m not in seen and m not in known \
                and m.lower() != key.lower() and re.match(r"^[A-Za-z]\w*$", m):
            seen.add(m)
            good.append(m)
    return good


def replace(text, s, e, new):
    return text[:s] + new + text[e:]


def entry_text_span(text, e):
    """The entry with its line when it stands alone on it."""
    s, end = e.start, e.end
    ls = text.rfind("\n", 0, s) + 1
    le = text.find("\n", end)
    le = len(text) if le < 0 else le
    if text[ls:s].strip() == "" and text[end:le].strip() == "" or \
            re.match(r"^\s*//", text[end:le]):
        return ls, min(le + 1, len(text))
    return s, end


BOGUS_WORDS = ["wibble", "frobnicate", "quux", "blorp"]


def text_candidates(tut, relfile, text, known):
    """Every concrete text mutation of one dictionary file."""
    fname = os.path.basename(relfile)
    cands = []
    toks = tokenize(text)
    entries = parse_entries(toks, 0, len(toks), "", [])

    def add(kind, e, what, new):
        cands.append(Mutation(tut, relfile, kind, e.path if e else "", what,
                              new_text=new.encode()))

    byPath = {e.path: e for e in walk(entries)}

    for e in walk(entries):
        if e.kind in ("directive", "macro"):
            continue
        p = spec_for(fname, e.path, tut)
        if p is None or p["t"] == SKIP:
            continue
        t = p["t"]
        req = p.get("req", False)
        isName = p.get("name", False)
        spell = p.get("spell",
                      req if (fname == "controlDict" or isName) else True)

        # missing
        if req:
            s, end = entry_text_span(text, e)
            add("missing", e, "entry removed", replace(text, s, end, ""))

        # misspelt keyword
        if spell and not e.key.startswith("("):
            for m in misspellings(e.key, known)[:6]:
                add("misspelt", e, "keyword misspelt as '%s'" % m,
                    replace(text, e.ktok.s, e.ktok.e, m))

        # given twice
        if not e.inList or e.key.startswith("(") or e.key == "default":
            s, end = e.start, e.end
            dup = text[s:end]
            if e.kind == "prim" and value_kind(e.vtoks) == "num":
                what = "given twice (the second '%s %s')" % (
                    e.key, other_number(e.vtoks[0].val))
                dup = "%s %s;" % (e.key, other_number(e.vtoks[0].val))
            else:
                what = "given twice"
            add("duplicate", e, what, replace(text, end, end, "\n" + dup))

        if e.kind == "dict":
            if t == D:
                # a dictionary given as a number
                if not e.inList:
                    add("wrongType", e, "a number for the sub-dictionary",
                        replace(text, e.open.s, e.close.e, "3;"))
                # its closing brace missing
                add("missingBrace", e, "closing '}' removed",
                    replace(text, e.close.s, e.close.e, ""))
            continue

        if e.kind != "prim" or not e.vtoks:
            continue
        vk = value_kind(e.vtoks)
        vs, ve = e.vtoks[0].s, e.vtoks[-1].e
        val = text[vs:ve]

        def setv(new):
            return replace(text, vs, ve, new)

        if vk == "macro":
            continue

        # a semicolon missing: the next entry runs into this one
        nxt = next_token(toks, e.semi)
        if e.semi is not None and nxt is not None \
                and not is_punct(nxt, "}") and not is_punct(nxt, ")"):
            add("missingSemicolon", e, "';' after '%s' removed" % val,
                replace(text, e.semi.s, e.semi.e, ""))

        if t in (S, L) and vk == "num":
            for w in BOGUS_WORDS[:2]:
                add("wrongType", e, "word '%s' for the number %s" % (w, val),
                    setv(w))
            add("wrongType", e, "list (1 2 3) for the number %s" % val,
                setv("(1 2 3)"))
            if t == L:
                add("wrongType", e, "non-integer 2.5 for the integer %s" % val,
                    setv("2.5"))
                add("wrongType", e, "1e300 (no integer) for %s" % val,
                    setv("1e300"))
            for nv in ("nan", "inf", "-inf"):
                add("nanInf", e, "%s for %s" % (nv, val), setv(nv))
            for b in p.get("bad", []):
                nv = negate(val) if b == NEG else b
                add("outOfRange", e, "%s for %s" % (nv, val), setv(nv))
        elif t == W and vk == "word":
            add("wrongType", e, "number 42 for the word %s" % val, setv("42"))
            add("wrongType", e, "list (a b) for the word %s" % val,
                setv("(a b)"))
            if p.get("words") or p.get("ref"):
                valid = set(p.get("words", []))
                for m in misspellings(val, known)[:3] + BOGUS_WORDS[2:3]:
                    if m not in valid:
                        add("outOfRange", e, "unknown word '%s' for %s"
                            % (m, val), setv(m))
        elif t == B and vk == "word":
            add("wrongType", e, "word 'maybe' for the switch %s" % val,
                setv("maybe"))
            add("wrongType", e, "list (yes no) for the switch %s" % val,
                setv("(yes no)"))
        elif t == V and vk == "vector":
            comps = [v.val for v in e.vtoks[1:-1]]
            add("wrongType", e, "number 1 for the vector %s" % val, setv("1"))
            add("wrongType", e, "word 'up' for the vector %s" % val,
                setv("up"))
            add("wrongType", e, "two components (%s %s) for %s"
                % (comps[0], comps[1], val),
                setv("(%s %s)" % (comps[0], comps[1])))
            add("wrongType", e, "four components for %s" % val,
                setv("(%s 0)" % " ".join(comps)))
            for k in range(3):
                for nv in ("nan", "inf"):
                    c = list(comps)
                    c[k] = nv
                    add("nanInf", e, "%s in component %d of %s" % (nv, k, val),
                        setv("(%s)" % " ".join(c)))
            if p.get("nonzero"):
                add("outOfRange", e, "(0 0 0) for %s" % val, setv("(0 0 0)"))
            inv = p.get("invert")
            if inv:
                other = byPath.get(e.path.rsplit("/", 1)[0] + "/" + inv
                                   if "/" in e.path else inv)
                if other is not None and other.kind == "prim":
                    os_, oe = other.vtoks[0].s, other.vtoks[-1].e
                    oval = text[os_:oe]
                    if oval != val:
                        # max and min swapped (the later span first)
                        a, b = sorted([(vs, ve, oval), (os_, oe, val)])
                        new = text[:a[0]] + a[2] + text[a[1]:b[0]] + b[2] \
                            + text[b[1]:]
                        add("outOfRange", e, "%s and %s swapped (max below "
                            "min)" % (e.key, other.key), new)
        elif t == WL and vk in ("wordlist",):
            add("wrongType", e, "number 3 for the list %s" % val, setv("3"))
            add("outOfRange", e, "unknown axis in (x w) for %s" % val,
                setv("(x w)"))
            add("outOfRange", e, "unknown axis in (q) for %s" % val,
                setv("(q)"))
        elif t == NL and vk in ("numlist", "vector"):
            comps = [v.val for v in e.vtoks[1:-1]]
            add("wrongType", e, "word 'fast' for the list", setv("fast"))
            c = list(comps)
            c[len(c) // 2] = "fast"
            add("wrongType", e, "a word inside the list", setv("(%s)"
                                                              % " ".join(c)))
            c = list(comps)
            c[len(c) // 2] = "nan"
            add("nanInf", e, "nan inside the list", setv("(%s)" % " ".join(c)))
            c = list(comps)
            c[-1] = "inf"
            add("nanInf", e, "inf as the last element", setv("(%s)"
                                                             % " ".join(c)))
            for b in p.get("bad", []):
                add("outOfRange", e, "%s for the list" % b, setv(b))

    # a ')' missing: the list runs on to the end of the file
    for e in walk(entries):
        p = spec_for(fname, e.path, tut)
        if e.kind == "prim" and p and p["t"] in (V, WL, NL) \
                and value_kind(e.vtoks) in ("vector", "wordlist", "numlist"):
            c = e.vtoks[-1]
            add("missingBrace", e, "closing ')' of %s removed"
                % text[e.vtoks[0].s:c.e], replace(text, c.s, c.e, ""))

    # whole-file breakage
    add("emptyFile", None, "empty file", "")
    add("emptyFile", None, "only the FoamFile header", header_only(text))
    cands.append(Mutation(tut, relfile, "binary", "", "replaced by random bytes",
                          new_text=lambda rng: random_bytes(rng, 64, 4096)))
    for e in entries:
        p = spec_for(fname, e.path, tut)
        if e.kind in ("prim", "dict") and p and p.get("req"):
            s = e.ktok.s
            cands.append(Mutation(
                tut, relfile, "binary", e.path,
                "random bytes inserted before the keyword",
                new_text=lambda rng, s=s: (text[:s].encode()
                                           + random_bytes(rng, 8, 64)
                                           + text[s:].encode())))
    return cands


def header_only(text):
    m = re.search(r"FoamFile\s*\{[^}]*\}", text)
    return (m.group(0) + "\n") if m else ""


def random_bytes(rng, lo, hi):
    n = rng.randint(lo, hi)
    b = bytearray(rng.getrandbits(8) for _ in range(n))
    b[0] = 0x01         # a control character: never a valid start
    return bytes(b)


def next_token(toks, t):
    if t is None:
        return None
    for k, x in enumerate(toks):
        if x is t:
            return toks[k + 1] if k + 1 < len(toks) else None
    return None


def negate(val):
    return val[1:] if val.startswith("-") else "-" + val


def other_number(val):
    try:
        x = float(val)
    except ValueError:
        return "2"
    return repr(2 * x + 1) if "." in val or "e" in val.lower() \
        else str(int(x) * 2 + 1)


# ---- checkpoints (h5py on the copy)

def h5_layout(path):
    import h5py
    out = []
    with h5py.File(path, "r") as f:
        attrs = dict(f.attrs)

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out.append((name, obj.shape, int(obj.attrs.get("flags", 3))))
        f.visititems(visit)
        groups = [k for k in f.keys() if k != "state"]
    return attrs, out, groups


def h5_candidates(tut, relfile, path, sets, restart):
    """sets: {name: model} of constant/sphDemProperties"""
    import h5py  # noqa: F401
    attrs, dsets, groups = h5_layout(path)
    size = os.path.getsize(path)
    dirTime = float(attrs["time"])
    tag = " (restart)" if restart else ""
    cands = []

    def add(kind, entry, what, **kw):
        cands.append(Mutation(tut, relfile, kind, entry, what + tag,
                              restart=restart, **kw))

    for frac in (0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99):
        n = max(1, int(size * frac))
        add("h5Truncated", "", "truncated to %d of %d bytes" % (n, size),
            h5=lambda p, rng, n=n: truncate(p, n))
    add("emptyFile", "", "empty file", h5=lambda p, rng: truncate(p, 0))
    add("binary", "", "replaced by random bytes",
        h5=lambda p, rng: open(p, "wb").write(random_bytes(rng, 512, 8192)))
    for name, shape, flags in dsets:
        if shape and shape[0] > 0:
            for nflip in (1, 3):
                add("h5Flipped", name, "%d byte(s) flipped inside the data"
                    % nflip, h5=lambda p, rng, name=name, k=nflip:
                    flip_bytes(p, name, k, rng))
        setName, _, field = name.partition("/")
        if "/" not in name:
            continue
        if restart:
            removable = bool(flags & 1) and setName in sets
        else:
            # a fresh start initialises the fields the fill does not write;
            # the positions and ids it cannot, nor a liquid's volumes
            removable = field in ("position", "id") or (
                field == "volume" and sets.get(setName) == "sph")
        if removable:
            add("h5Removed", name, "dataset removed",
                h5=lambda p, rng, name=name: h5_delete(p, name))
    for g in groups:
        if g in sets or restart:
            add("h5Removed", g, "group removed",
                h5=lambda p, rng, g=g: h5_delete(p, g))
    add("h5Removed", "time", "attribute removed",
        h5=lambda p, rng: h5_delattr(p, "time"))
    for v in (dirTime + 0.5, dirTime + 1e300, dirTime - 1.0, float("nan"),
              float("inf")):
        add("h5Time", "time", "time attribute %r in the directory %g"
            % (v, dirTime), h5=lambda p, rng, v=v: h5_setattr(p, "time", v))
    add("h5Time", "time", "time attribute a string",
        h5=lambda p, rng: h5_setattr(p, "time", "zero"))
    add("h5Time", "version", "version attribute 99",
        h5=lambda p, rng: h5_setattr(p, "version", 99))
    add("h5Time", "format", "format attribute 'HDF5 data'",
        h5=lambda p, rng: h5_setattr(p, "format", b"HDF5 data"))
    for g in groups:
        if g in sets:
            add("h5Time", g + ".size", "set size attribute one too small",
                h5=lambda p, rng, g=g: h5_setsize(p, g, -1))
            add("h5Time", g + ".size", "set size attribute -1",
                h5=lambda p, rng, g=g: h5_setsize(p, g, None))
    return cands


def truncate(p, n):
    with open(p, "r+b") as f:
        f.truncate(n)


def flip_bytes(p, name, k, rng):
    import h5py
    with h5py.File(p, "r") as f:
        d = f[name]
        if d.chunks:
            info = d.id.get_chunk_info(rng.randrange(d.id.get_num_chunks()))
            off, n = info.byte_offset, info.size - (4 if d.fletcher32 else 0)
        else:
            off, n = d.id.get_offset(), d.id.get_storage_size()
    with open(p, "r+b") as f:
        # distinct 16-bit words, each changed by a non-zero byte
        words = rng.sample(range(n // 2), min(k, n // 2))
        for w in words:
            pos = off + 2 * w + rng.randrange(2)
            f.seek(pos)
            b = f.read(1)[0]
            f.seek(pos)
            f.write(bytes([b ^ rng.randint(1, 255)]))


def h5_delete(p, name):
    import h5py
    with h5py.File(p, "a") as f:
        del f[name]


def h5_delattr(p, name):
    import h5py
    with h5py.File(p, "a") as f:
        del f.attrs[name]


def h5_setattr(p, name, v):
    import h5py
    with h5py.File(p, "a") as f:
        f.attrs[name] = v


def h5_setsize(p, g, delta):
    import h5py
    import numpy
    with h5py.File(p, "a") as f:
        n = int(f[g].attrs["size"])
        f[g].attrs["size"] = numpy.int64(-1 if delta is None else n + delta)


# --------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------

def limit():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run(cmd, cwd, log):
    """(exit code or None for a hang, seconds); a signal is -N"""
    t0 = time.time()
    with open(log, "wb") as out:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL, start_new_session=True,
                             preexec_fn=limit)
        try:
            code = p.wait(TIMEOUT)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            code = None
    return code, time.time() - t0


def app_for(m):
    if m.relfile == "system/fillDict":
        return ["fillParticles"]
    if m.relfile == "constant/viscometerProperties":
        return ["viscometerSetup"]
    return ["sphDemFoam", "-checkInput"]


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
    cmd = app_for(m)
    log = os.path.join(d, "log")
    code, secs = run(cmd, d, log)
    text = open(log, "rb").read().decode("utf-8", "replace")
    app = " ".join(cmd)
    where = "see %s" % log
    crash = [c for c in CRASH_PATTERNS if c in text]
    if code is None:
        ok, why = False, "hang: %s still running after %d s; %s" % (
            app, TIMEOUT, where)
    elif code < 0 or code >= 128 or crash:
        sig = ("signal %d" % -code) if code < 0 else "exit %d" % code
        ok, why = False, "crash (%s%s) in %s: %s; %s" % (
            sig, (", '" + crash[0] + "'") if crash else "", app,
            one_line(first_fatal(text) or text[-300:]), where)
    elif code == 0:
        ok, why = False, "accepted: %s exited 0; %s" % (app, where)
    elif not names_file(error_part(text), m.fname):
        ok, why = False, "the error does not name %s: %s; %s" % (
            m.fname, one_line(first_fatal(text) or error_part(text)[-300:]),
            where)
    else:
        ok, why = True, "%s stops naming %s (exit %d, %.1f s)" % (
            app, m.fname, code, secs)
    return ok, "fuzz %03d %s -> %s" % (num, m.label(), why), \
        one_line(first_fatal(text), 300)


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
        for cmd in steps:
            log = os.path.join(base, "log." + cmd[0])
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
              os.path.join(rdir, "log.sphDemFoam")):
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
        cands += h5_candidates(tut, CHECKPOINT,
                               os.path.join(info["dir"], CHECKPOINT),
                               info["sets"], False)
        if info["restartTime"]:
            rel = info["restartTime"] + "/particles.h5"
            cands += h5_candidates(tut, rel,
                                   os.path.join(info["restartDir"], rel),
                                   info["sets"], True)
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
    a random file with that kind left, a random mutation of it."""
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
            m = files[f].pop(rng.randrange(len(files[f])))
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
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_case, k + 1, m, prepared, casesDir)
                   for k, m in enumerate(chosen)]
        outcomes = []
        for fut in futures:
            ok, line, fatal = fut.result()
            print(("PASS " if ok else "FAIL ") + line, flush=True)
            outcomes.append((ok, line, fatal))
            if ok:
                shutil.rmtree(os.path.join(casesDir, line.split()[1]),
                              ignore_errors=True)

    nFail = sum(1 for ok, _, _ in outcomes if not ok)
    kinds = sorted({m.kind for m in chosen})
    summary = ("fuzzInput: %d bad inputs (seed %d, %d kinds, %d tutorials) "
               "in %.0f s: %d stopped as required, %d failed"
               % (len(chosen), SEED, len(kinds), len(cands),
                  time.time() - t0, len(chosen) - nFail, nFail))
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
