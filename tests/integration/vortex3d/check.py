#!/usr/bin/python3
"""Checks of the vortex3d integration tests on postProcessing/diagnostics.csv.

  check.py decay CASE RATE TOL       E(t)/E(0) within TOL (relative) of exp(-RATE t) at every row
  check.py loss CASE MAXLOSS         relative energy loss at the last row <= MAXLOSS; prints it
  check.py order COARSE FINE MIN     log2(loss(COARSE)/loss(FINE)) >= MIN
"""
import math
import sys

import numpy as np


def table(case):
    path = case + "/postProcessing/diagnostics.csv"
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    names = lines[0].strip().split(",")
    rows = np.array([[float(v) for v in l.strip().split(",")] for l in lines[1:]])
    return {n: rows[:, i] for i, n in enumerate(names)}


def loss(case):
    d = table(case)
    return 1 - d["kineticEnergy"][-1] / d["kineticEnergy"][0], d["time"][-1]


def main():
    what = sys.argv[1]
    if what == "decay":
        case, rate, tol = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
        d = table(case)
        ratio = d["kineticEnergy"] / d["kineticEnergy"][0]
        expected = np.exp(-rate * d["time"])
        err = np.max(np.abs(ratio / expected - 1))
        print(f"{case}: max |E/E0 / exp(-{rate} t) - 1| = {err:.3e} (t = {d['time'][-1]:g}, "
              f"tolerance {tol:g})")
        return 0 if err <= tol else 1
    if what == "loss":
        case, limit = sys.argv[2], float(sys.argv[3])
        l, t = loss(case)
        print(f"{case}: relative energy loss {l:.3e} at t = {t:g} (limit {limit:g})")
        return 0 if 0 <= l <= limit else 1
    if what == "order":
        coarse, fine, minimum = sys.argv[2], sys.argv[3], float(sys.argv[4])
        lc, lf = loss(coarse)[0], loss(fine)[0]
        order = math.log2(lc / lf)
        print(f"order of the energy loss {coarse} -> {fine}: {order:.2f} (at least {minimum:g})")
        return 0 if order >= minimum else 1
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main())
