#!/usr/bin/python3
"""Compares two vortex3d runs of one case: every dataset of <time>/fields.h5 and every column
of postProcessing/diagnostics.csv, relative to the reference run's largest magnitude.

usage: compare_runs.py REFERENCE OTHER TIME TOLERANCE
Exit 1 if a difference exceeds TOLERANCE (relative); prints each measured difference."""
import csv
import sys

import h5py
import numpy as np

ref, other, time, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
worst = 0.0
with h5py.File(f"{ref}/{time}/fields.h5", "r") as a, h5py.File(f"{other}/{time}/fields.h5", "r") as b:
    if sorted(a.keys()) != sorted(b.keys()):
        sys.exit(f"datasets differ: {sorted(a.keys())} vs {sorted(b.keys())}")
    for name in a:
        x, y = a[name][...], b[name][...]
        scale = max(np.max(np.abs(x)), 1e-300)
        d = float(np.max(np.abs(x - y))) / scale
        print(f"fields.h5 {name}: max |difference| / max |value| = {d:.3g}")
        worst = max(worst, d)


def rows(case):
    with open(f"{case}/postProcessing/diagnostics.csv") as f:
        lines = [l for l in f if not l.startswith("#")]
    r = list(csv.reader(lines))
    return r[0], np.array([[float(v) for v in row] for row in r[1:]])


ha, ra = rows(ref)
hb, rb = rows(other)
if ha != hb or ra.shape != rb.shape:
    sys.exit(f"diagnostics.csv: different columns or rows ({ra.shape} vs {rb.shape})")
# dissipationFromEnergy is a difference quotient of kineticEnergy over the sample spacing h: its
# round-off is that of E / h (set below).
col = {name: c for c, name in enumerate(ha)}
# Quantities that vanish (momenta, divergences: round-off themselves) are compared against the
# scale they vanish relative to: mass × speed for momentum, × box length for angular momentum,
# speed / dx ~ max |omega| for the divergences, speed × max |omega| for the helicity; the others against their own largest value.
speed = float(np.sqrt(2 * np.max(ra[:, col["kineticEnergy"]])))
mass = float(np.max(ra[:, col["mass"]]))
length = mass ** (1 / 3)  # rho = 1 in these cases: the box volume is the mass
with h5py.File(f"{ref}/{time}/fields.h5", "r") as a:
    vorticity = float(np.max(np.abs(a["omega"][...])))
for name, c in col.items():
    x, y = ra[:, c], rb[:, c]
    if not np.array_equal(np.isnan(x), np.isnan(y)):
        sys.exit(f"diagnostics.csv {name}: NaN in different rows")
    ok = ~np.isnan(x)
    if name.startswith("momentum"):
        scale = mass * speed
    elif name.startswith("angularMomentum"):
        scale = mass * speed * length
    elif name.startswith("maxDivergence"):
        scale = vorticity
    elif name == "helicity":
        scale = speed * vorticity
    elif name == "dissipationFromEnergy":
        h = float(np.min(np.diff(ra[:, col["time"]])))
        scale = float(np.max(ra[:, col["kineticEnergy"]])) / h
    else:
        scale = float(np.max(np.abs(x[ok]))) if ok.any() else 1.0
    d = float(np.max(np.abs(x[ok] - y[ok]))) / max(scale, 1e-300) if ok.any() else 0.0
    print(f"diagnostics.csv {name}: {d:.3g}")
    worst = max(worst, d)
print(f"largest relative difference {worst:.3g} (tolerance {tol:.3g})")
sys.exit(0 if worst <= tol else 1)
