#!/usr/bin/python3
"""Compares two pic3d runs of one case at one time: U and p of <time>/fields.h5, the particles
of <time>/particles.h5 as a set, and every column of postProcessing/diagnostics.csv, each
relative to the reference run's scale (stated below). Particle order differs between rank counts
(each rank writes its own, rank order), so both sets are sorted by x: the reference's smallest
gap between sorted x values must exceed the position tolerance by far, so that round-off cannot
reorder them.

usage: pic3d_compare.py REFERENCE OTHER TIME TOLERANCE [countParticles]
countParticles: compare the particles by count only (a tolerance too coarse to match sets by x).
Exit 1 if a difference exceeds TOLERANCE (relative); prints each measured difference."""
import csv
import sys

import h5py
import numpy as np

ref, other, time, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
count_only = len(sys.argv) > 5 and sys.argv[5] == "countParticles"
worst = 0.0


def report(what, d):
    global worst
    print(f"{what}: {d:.3g}")
    worst = max(worst, d)


def relative(x, y, scale):
    return float(np.max(np.abs(x - y))) / max(scale, 1e-300)


with h5py.File(f"{ref}/{time}/fields.h5", "r") as a, h5py.File(f"{other}/{time}/fields.h5", "r") as b:
    if sorted(a.keys()) != sorted(b.keys()):
        sys.exit(f"fields.h5 datasets differ: {sorted(a.keys())} vs {sorted(b.keys())}")
    for name in a:
        x, y = a[name][...].astype(float), b[name][...].astype(float)
        report(f"fields.h5 {name} (max |difference| / max |value|)", relative(x, y, np.max(np.abs(x))))
    speed = float(np.max(np.abs(a["U"][...])))

with h5py.File(f"{ref}/{time}/particles.h5", "r") as a, h5py.File(f"{other}/{time}/particles.h5", "r") as b:
    if sorted(a.keys()) != sorted(b.keys()):
        sys.exit(f"particles.h5 datasets differ: {sorted(a.keys())} vs {sorted(b.keys())}")
    xa, xb = a["x"][...], b["x"][...]
    if xa.shape != xb.shape:
        sys.exit(f"particles.h5: {xa.shape[0]} vs {xb.shape[0]} particles")
    length = float(np.max(xa) - np.min(xa))
    if count_only:
        print(f"particles: {xa.shape[0]} in both (compared by count)")
    oa, ob = np.argsort(xa[:, 0], kind="stable"), np.argsort(xb[:, 0], kind="stable")
    gap = float(np.min(np.diff(xa[oa, 0])))
    print(f"particles: {xa.shape[0]}, smallest gap of sorted x {gap:.3g} (box {length:.3g})")
    if count_only:
        pass
    elif gap <= 100 * tol * length:
        sys.exit("particles: sorted x values too close to match the sets by x")
    for name in [] if count_only else a:
        x, y = a[name][...][oa], b[name][...][ob]
        scale = length if name == "x" else float(np.max(np.abs(x)))
        report(f"particles.h5 {name} (as a set, against max |value|)", relative(x, y, scale))


def rows(case):
    with open(f"{case}/postProcessing/diagnostics.csv") as f:
        r = list(csv.reader(l for l in f if not l.startswith("#")))
    return r[0], np.array([[float(v) for v in row] for row in r[1:]])


ha, ra = rows(ref)
hb, rb = rows(other)
if ha != hb or ra.shape != rb.shape:
    sys.exit(f"diagnostics.csv: different columns or rows ({ra.shape} vs {rb.shape})")
col = {name: c for c, name in enumerate(ha)}
# Vanishing quantities (momenta, divergence: round-off themselves) against the scale they vanish
# relative to: mass x speed for momentum, x box length for angular momentum, speed / dx for the
# divergence, speed x max |omega| ~ speed^2 / dx for the helicity; the others against their own
# largest value.
mass = float(np.max(ra[:, col["mass"]]))
with h5py.File(f"{ref}/{time}/fields.h5", "r") as a:
    cells = a["U"].shape[0:3]
dx = length / max(cells)
for name, c in col.items():
    x, y = ra[:, c], rb[:, c]
    if not np.array_equal(np.isnan(x), np.isnan(y)):
        sys.exit(f"diagnostics.csv {name}: NaN in different rows")
    ok = ~np.isnan(x)  # dissipationFromEnergy's first row
    x, y = x[ok], y[ok]
    if name == "dissipationFromEnergy":
        # a difference quotient of kineticEnergy over the sample spacing h: the round-off of E / h
        scale = float(np.max(ra[:, col["kineticEnergy"]])) / float(np.min(np.diff(ra[:, 0])))
    elif name.startswith("momentum"):
        scale = mass * speed
    elif name.startswith("angularMomentum"):
        scale = mass * speed * length
    elif name.startswith("maxDivergence"):
        scale = speed / dx
    elif name == "helicity":
        scale = speed * speed / dx
    else:
        scale = float(np.max(np.abs(x)))
    report(f"diagnostics.csv {name}", relative(x, y, scale) if scale > 0 else 0.0)
print(f"largest relative difference {worst:.3g} (tolerance {tol:.3g})")
sys.exit(0 if worst <= tol else 1)
