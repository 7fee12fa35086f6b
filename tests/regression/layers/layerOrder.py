#!/usr/bin/env python3
"""
slurryFoam: tests/regression/layers/layerOrder.py

Description
    Checks the layer order of the libraries under src/: the order written
    in src/README.md (the line 'Layer order: core < io < ...') must be the
    build order of Allwmake, name every library folder of src/, and every
    src/<lib>/Make/options may include (-I$(SLURRY_SRC)/<x>/...) and link
    (-lslurry<X>) only libraries below <lib>.  Applications and unit tests
    may use any library.  Prints one PASS/FAIL line per rule and library.

Usage
    layerOrder.py <project top>
"""
import os
import re
import sys

top = sys.argv[1]
src = os.path.join(top, "src")
results = []


def report(ok, what):
    results.append(ok)
    print(("PASS " if ok else "FAIL ") + what)


def readme_order():
    text = open(os.path.join(src, "README.md")).read()
    m = re.search(r"^Layer order:\s*(.+)$", text, re.M)
    if not m:
        return None
    return [w.strip().strip("`") for w in m.group(1).split("<")]


def allwmake_order():
    text = open(os.path.join(top, "Allwmake")).read()
    m = re.search(r"^for lib in (.+)$", text, re.M)
    return m.group(1).split() if m else None


def library_name(lib):
    """libslurryX of src/<lib>/Make/files"""
    text = open(os.path.join(src, lib, "Make", "files")).read()
    m = re.search(r"^LIB\s*=\s*\S*/lib(\w+)\s*$", text, re.M)
    return m.group(1) if m else None


order = readme_order()
report(order is not None, "layers: src/README.md states the layer order")
if order is None:
    sys.exit(0)
build = allwmake_order()
report(build == order, "layers: Allwmake builds in the layer order (%s)"
       % " ".join(build or ["?"]))

folders = sorted(d for d in os.listdir(src)
                 if os.path.isfile(os.path.join(src, d, "Make", "files")))
missing = [d for d in folders if d not in order]
report(not missing, "layers: every library of src/ has its layer"
       + (" (missing: %s)" % " ".join(missing) if missing else ""))

names = {}
for lib in order:
    if lib in folders:
        names[library_name(lib)] = lib

for rank, lib in enumerate(order):
    if lib not in folders:
        report(False, "layers: %s of the layer order is no library of src/"
               % lib)
        continue
    options = open(os.path.join(src, lib, "Make", "options")).read()
    options = re.sub(r"/\*.*?\*/", "", options, flags=re.S)
    used = set(re.findall(r"\$\(SLURRY_SRC\)/(\w+)/", options))
    linked = set(re.findall(r"-l(slurry\w+)", options))
    bad = []
    for u in sorted(used):
        if u not in order or order.index(u) >= rank:
            bad.append("includes " + u)
    for l in sorted(linked):
        target = names.get(l)
        if target is None or order.index(target) >= rank:
            bad.append("links " + l)
    report(not bad, "layers: %s uses only libraries below it%s"
           % (lib, (" (" + ", ".join(bad) + ")") if bad else ""))
