"""Fuzzed bad input (fuzz.py): a small reader of OpenFOAM dictionaries
that keeps the text positions of every token and entry, so that the
mutations can edit the text in place."""

import re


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
