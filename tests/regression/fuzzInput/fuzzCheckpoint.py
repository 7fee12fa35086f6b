"""Fuzzed bad input (fuzz.py): the mutations of a checkpoint
(0/particles.h5 or a restart's), made with h5py on the case's copy: the
file truncated, empty or of random bytes, bytes flipped inside a dataset,
a dataset, set or attribute removed, a wrong time (version, format, set
size) attribute.  h5py is imported only where it is used: without it
fuzz.py skips these kinds."""

import os

from fuzzSpec import Mutation, random_bytes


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


def h5_candidates(tut, relfile, path, sets, restart, coupled):
    """sets: {name: model} of constant/sphDemProperties; coupled: the
    name of the fluid set of constant/couplingProperties"""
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
        # a fresh start initialises the fields the fill does not write, a
        # restart needs every field of its set-up (flags 1: restart); the
        # volume only serves a fill's liquid (its mass) and the coupling
        if restart:
            removable = bool(flags & 1) and setName in sets \
                and field != "volume"
        else:
            removable = field in ("position", "id") or (
                field == "volume" and setName == coupled)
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
