"""Fuzzed bad input (fuzz.py): the mutations of a dictionary file, every
candidate drawn from SPEC (an entry missing, misspelt, of the wrong type,
out of range, nan/inf or given twice; a brace or semicolon missing; the
file empty or of random bytes)."""

import os
import re

from fuzzDictReader import is_punct, parse_entries, tokenize, value_kind, walk
from fuzzSpec import (B, D, L, NEG, NL, S, SKIP, TOP, V, W, WL, Mutation,
                      random_bytes, spec_for)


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

        # given twice (the same text again after it)
        add("duplicate", e, "given twice",
            replace(text, e.end, e.end, "\n" + text[e.start:e.end]))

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
        # (not before a '}', nor before a macro, which may expand to nothing)
        if e.semi is not None and nxt is not None \
                and not is_punct(nxt, "}") and not is_punct(nxt, ")") \
                and not nxt.val.startswith(("$", "#")):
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


def next_token(toks, t):
    if t is None:
        return None
    for k, x in enumerate(toks):
        if x is t:
            return toks[k + 1] if k + 1 < len(toks) else None
    return None


def negate(val):
    return val[1:] if val.startswith("-") else "-" + val
