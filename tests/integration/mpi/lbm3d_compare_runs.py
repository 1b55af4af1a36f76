#!/usr/bin/python3
"""Compares an lbm3d run with -parallel against the serial run of the same case.
  - every written time's fields.h5 (f, rho, U, stress, solid and the attributes): bit for bit
    (compare_h5.py);
  - postProcessing/diagnostics.csv and forces.csv: the same rows and columns, values equal to
    round-off. The ranks sum their slabs and then the partial sums, a different association of
    the serial sum of N = nx ny nz terms, which changes a sum by at most (N - 1) eps sum|terms|:
    tolerance N eps relative to the column's scale (its largest magnitude; momenta against mass
    x speed, angular momenta against that x box length, forces against the largest |F|).
usage: lbm3d_compare_runs.py SERIAL PARALLEL"""
import csv
import os
import subprocess
import sys

import numpy as np

ref, other = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
times = sorted((t for t in os.listdir(ref) if t.replace(".", "").isdigit() and t != "0"), key=float)
if not times or times != sorted((t for t in os.listdir(other) if t.replace(".", "").isdigit()
                                 and t != "0"), key=float):
    sys.exit(f"{other}: written times differ from {ref}'s ({times})")
for t in times:
    r = subprocess.run(["/usr/bin/python3", f"{here}/compare_h5.py", f"{ref}/{t}/fields.h5",
                        f"{other}/{t}/fields.h5"])
    if r.returncode:
        sys.exit(f"{other}/{t}/fields.h5 is not bit-identical to the serial run's")
print(f"fields.h5 bit-identical at times {' '.join(times)}")


def table(case, name):
    with open(f"{case}/postProcessing/{name}") as f:
        r = list(csv.reader(l for l in f if not l.startswith("#")))
    return r[0], np.array([[float(v) for v in row] for row in r[1:]])


with open(f"{ref}/system/meshDict") as f:
    cells = int(np.prod([int(v) for v in next(l for l in f if l.startswith("cells")).split("=")[1].split()]))
tol = cells * 2.2e-16
worst = 0.0
for name in ("diagnostics.csv", "forces.csv"):
    (ha, a), (hb, b) = table(ref, name), table(other, name)
    if ha != hb or a.shape != b.shape:
        sys.exit(f"{name}: columns or rows differ ({a.shape} vs {b.shape})")
    col = {c: i for i, c in enumerate(ha)}
    for c, i in col.items():
        if not np.array_equal(np.isnan(a[:, i]), np.isnan(b[:, i])):
            sys.exit(f"{name} {c}: NaN in different rows")
        ok = ~np.isnan(a[:, i])  # dissipationFromEnergy's first row
        if c == "dissipationFromEnergy":
            # a difference quotient of kineticEnergy over the sample spacing h: E / h's round-off
            scale = np.max(a[:, col["kineticEnergy"]]) / np.min(np.diff(a[:, 0]))
        elif name == "diagnostics.csv" and c.startswith(("momentum", "angularMomentum")):
            mass = np.max(np.abs(a[:, col["mass"]]))
            speed = np.sqrt(2 * np.max(a[:, col["kineticEnergy"]]))
            scale = mass * speed * (1 if c.startswith("momentum") else mass ** (1 / 3))
        elif name == "forces.csv" and c in ("Fx", "Fy", "Fz"):
            scale = np.max(np.abs(a[:, 1:4]))
        else:
            scale = np.max(np.abs(a[:, i]))
        d = np.max(np.abs(a[ok, i] - b[ok, i])) / max(scale, 1e-300) if ok.any() else 0.0
        worst = max(worst, d)
print(f"diagnostics.csv, forces.csv: largest relative difference {worst:.3g} (tolerance {tol:.3g})")
sys.exit(0 if worst <= tol else 1)
