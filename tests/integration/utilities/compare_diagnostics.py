#!/usr/bin/python3
"""Asserts that fieldDiagnostics' rows equal a solver's in-run rows at the times it wrote.

  compare_diagnostics.py CASE --after T0 --min-rows N

Reads CASE/postProcessing/diagnostics.csv (the solver's) and fieldDiagnostics.csv. For every
fieldDiagnostics row after T0 (the solver-written times; the start time's row of a solver may
come from seeded particles that no file holds) there must be a solver row at the same time
(1e-12 relative), and every column must agree to 1e-12 relative:
|a - b| <= 1e-12 max(|a|, |b|, s), where s is the column's natural magnitude (mass M, momentum
M U, angular momentum M U L, energy U^2, enstrophy U^2/dx^2, helicity U^2/dx, divergence U/dx,
with U = sqrt(2 E)), so that quantities that are zero up to round-off (helicity of a
Taylor-Green flow) are compared at the round-off of the terms they are summed from. The columns
compared are those both files have: fieldDiagnostics' header (the METHODS 6 names) must be the
start of the solver's, which may append columns of its own (vortex3d's dissipationFromEnergy and
centroid_x/y/z, which no single time directory determines). At least N rows must be compared.
"""
import argparse
import glob
import math
import os
import sys

import h5py


def read_csv(path):
    comments, header, rows = [], None, []
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("#"):
                comments.append(line)
            elif header is None:
                header = line.split(",")
            elif line:
                rows.append([float(v) for v in line.split(",")])
    return comments, header, rows


def main():
    a = argparse.ArgumentParser()
    a.add_argument("case")
    a.add_argument("--after", type=float, default=0.0)
    a.add_argument("--min-rows", type=int, default=1)
    o = a.parse_args()
    post = os.path.join(o.case, "postProcessing")
    solver_comments, solver_header, solver_rows = read_csv(os.path.join(post, "diagnostics.csv"))
    comments, header, rows = read_csv(os.path.join(post, "fieldDiagnostics.csv"))
    failures = []
    if header != solver_header[:len(header)]:
        failures.append(f"fieldDiagnostics' header {header} is not the start of the solver's "
                        f"{solver_header}")
    solver_only = solver_header[len(header):]
    if comments != solver_comments:
        failures.append("the definitions comment lines differ")
    some_fields = sorted(glob.glob(os.path.join(o.case, "*", "fields.h5")))[0]
    with h5py.File(some_fields, "r") as f:
        dx = min(f.attrs["spacing"])
        length = max(f.attrs["spacing"] * f.attrs["cells"])
    col = {name: i for i, name in enumerate(header)}
    compared = 0
    worst = 0.0
    for row in rows:
        t = row[0]
        if t <= o.after:
            continue
        match = [r for r in solver_rows if abs(r[0] - t) <= 1e-12 * max(1.0, abs(t))]
        if len(match) != 1:
            failures.append(f"time {t}: {len(match)} solver rows at this time")
            continue
        ref = match[0]
        M = abs(ref[col["mass"]])
        U = math.sqrt(2 * abs(ref[col["kineticEnergy"]]))
        scale = {"mass": M, "kineticEnergy": U * U, "enstrophy": U * U / dx**2,
                 "dissipation": abs(ref[col["dissipation"]]), "helicity": U * U / dx,
                 "maxDivergence": U / dx, "maxDivergenceOmega": U / dx**2}
        for name, i in col.items():
            if name == "time":
                continue
            s = scale.get(name, M * U if name.startswith("momentum") else M * U * length)
            x, y = row[i], ref[i]
            worst = max(worst, abs(x - y) / max(abs(x), abs(y), s))
            if not abs(x - y) <= 1e-12 * max(abs(x), abs(y), s):
                failures.append(f"time {t}: {name} = {x!r} (fieldDiagnostics) vs {y!r} (solver), "
                                f"relative {abs(x - y) / max(abs(x), abs(y), s):.3g}")
        compared += 1
    if compared < o.min_rows:
        failures.append(f"only {compared} rows compared, expected at least {o.min_rows}")
    for f in failures:
        print("FAIL:", f)
    print(f"compare_diagnostics: {compared} rows of {len(header) - 1} columns compared "
          f"(solver-only columns not compared: {' '.join(solver_only) or 'none'}), largest "
          f"relative difference {worst:.3g}, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
