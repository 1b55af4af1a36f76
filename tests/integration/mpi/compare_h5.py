#!/usr/bin/python3
"""compare_h5.py A B: every dataset of A is in B with the same dtype, shape and bits, B has no
other dataset, and the root attributes are equal as values (strings compared decoded, since
h5py writes fixed-length and libfield variable-length strings)."""
import sys

import h5py
import numpy as np


def value(v):
    return v.decode() if isinstance(v, bytes) else v


def main():
    a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
    problems = []
    if sorted(a.keys()) != sorted(b.keys()):
        problems.append(f"datasets {sorted(a.keys())} != {sorted(b.keys())}")
    for name in a.keys():
        if name not in b:
            continue
        x, y = a[name][()], b[name][()]
        if x.dtype != y.dtype or x.shape != y.shape:
            problems.append(f"{name}: {x.dtype} {x.shape} != {y.dtype} {y.shape}")
        elif x.tobytes() != y.tobytes():
            problems.append(f"{name}: values differ")
    if sorted(a.attrs.keys()) != sorted(b.attrs.keys()):
        problems.append(f"attributes {sorted(a.attrs.keys())} != {sorted(b.attrs.keys())}")
    for key in a.attrs.keys():
        if key in b.attrs and not np.array_equal(np.asarray(value(a.attrs[key])),
                                                 np.asarray(value(b.attrs[key]))):
            problems.append(f"attribute {key}: {a.attrs[key]!r} != {b.attrs[key]!r}")
    for p in problems:
        print(f"{sys.argv[2]}: {p}", file=sys.stderr)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
