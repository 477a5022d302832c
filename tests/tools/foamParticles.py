"""Read OpenFOAM lagrangian IOFields (ascii or binary) of an isphLandslideFoam
case with numpy.  Used by the verification tests and tutorial plots.

Run with Debian's /usr/bin/python3 (python3-numpy, python3-matplotlib).
"""
import os
import re
import numpy as np

_TYPES = {
    "vectorField": (3, np.float64),
    "scalarField": (1, np.float64),
    "labelField": (1, np.int32),
}


def read_field(path):
    """Return the values of one IOField file as a numpy array."""
    with open(path, "rb") as f:
        data = f.read()
    head_end = data.index(b"}") + 1
    header = data[:head_end].decode("latin-1")
    fmt = re.search(r"format\s+(\w+);", header).group(1)
    cls = re.search(r"class\s+(\w+);", header).group(1)
    ncomp, dtype = _TYPES[cls]
    body = data[head_end:]
    # strip comment lines after the header
    m = re.search(rb"\n\s*(\d+)\s*\n?\s*\(", body)
    if m is None:
        # uniform list "N{value}" or empty
        m0 = re.search(rb"(\d+)\s*\{([^}]*)\}", body)
        if m0:
            n = int(m0.group(1))
            val = np.array(m0.group(2).decode().replace("(", " ").replace(")", " ").split(), dtype=dtype)
            return np.tile(val, (n, 1)) if ncomp > 1 else np.full(n, val[0], dtype=dtype)
        m1 = re.search(rb"\n\s*(\d+)\s*\(\s*\)", body)
        if m1:
            return np.zeros((0, ncomp) if ncomp > 1 else 0, dtype=dtype)
        raise ValueError("cannot parse " + path)
    n = int(m.group(1))
    start = m.end()
    if fmt == "binary":
        nbytes = n * ncomp * np.dtype(dtype).itemsize
        arr = np.frombuffer(body[start:start + nbytes], dtype=dtype).copy()
    else:
        text = body[start:].decode("latin-1")
        text = text[: text.rindex(")")]
        arr = np.array(text.replace("(", " ").replace(")", " ").split(), dtype=dtype)
    return arr.reshape(n, ncomp) if ncomp > 1 else arr


def time_dirs(case):
    """Time directories of a case that hold particles, sorted by time."""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d, "lagrangian")):
            out.append((t, d))
    return [d for t, d in sorted(out)]


def read_particles(case, time, cloud="particles"):
    """Dict of the particle fields of one time directory."""
    base = os.path.join(case, time, "lagrangian", cloud)
    fields = {}
    for name in os.listdir(base):
        try:
            fields[name] = read_field(os.path.join(base, name))
        except (KeyError, ValueError, AttributeError):
            pass
    return fields


def read_dat(path):
    """Columns of a postProcessing .dat file (comment lines skipped)."""
    return np.loadtxt(path, comments="#", ndmin=2)
