"""Fuzzed bad input (fuzz.py): the settings, the table SPEC of the
tutorials' dictionary entries with their bad values, and what a case is
(Mutation, and random_bytes which the dictionary and checkpoint
mutations share)."""

import fnmatch
import os


SEED = 20261225
NCASES = 400        # at least 100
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
        dict(t=W, words=["wendlandC2", "wendlandC4", "cubicSpline"])),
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


def path_match(path, pat):
    """fnmatch per level: a '*' stands for one keyword"""
    a, b = path.split("/"), pat.split("/")
    return len(a) == len(b) and all(fnmatch.fnmatchcase(x, y)
                                    for x, y in zip(a, b))


def spec_for(fname, path, tut):
    for f, pat, tuts, props in SPEC:
        if (f == "*" or f == fname) and path_match(path, pat) \
           and (tuts is None or tut in tuts):
            p = dict(props)
            key = (tut, fname, path)
            if key in REQUIRED_IN:
                p["req"] = REQUIRED_IN[key]
            return p
    return None


# --------------------------------------------------------------------------
# A case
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


def random_bytes(rng, lo, hi):
    n = rng.randint(lo, hi)
    b = bytearray(rng.getrandbits(8) for _ in range(n))
    b[0] = 0x01         # a control character: never a valid start
    return bytes(b)
