#!/usr/bin/python3
"""Checks fieldDiagnostics' rows for Taylor-Green fields against their closed forms.

  check_closed_forms.py CASE --field tgv3d|tgv2d --nu NU

make_case.py writes U with amplitude A = exp(-t) at each time t. Closed forms (METHODS 7, box
2 pi, rho = 1): 3D: E = A^2/8, enstrophy = 3 A^2/8; 2D: E = A^2/4, enstrophy = A^2/2; mass
(2 pi)^3, dissipation 2 nu enstrophy, and zero momentum, angular momentum about the centre,
helicity and central-difference divergence (the central differences of u_x and v_y cancel
exactly). On the cell-centred grid these hold to round-off for resolved modes: sums of
trigonometric products over a uniform periodic grid are exact and the spectral curl is exact
for them. Tolerance 1e-12 relative to each quantity's scale (the round-off of sums of 3e4 terms
is ~1e-15); zero quantities are compared to 1e-12 of their natural scale (M U, M U L, U^2/dx,
U/dx).
"""
import argparse
import math
import sys

rows_failed = []


def main():
    a = argparse.ArgumentParser()
    a.add_argument("case")
    a.add_argument("--field", required=True)
    a.add_argument("--nu", type=float, required=True)
    a.add_argument("--cells", type=int, required=True)
    o = a.parse_args()
    lines = [l.strip() for l in open(f"{o.case}/postProcessing/fieldDiagnostics.csv")
             if not l.startswith("#")]
    header = lines[0].split(",")
    rows = [dict(zip(header, map(float, l.split(",")))) for l in lines[1:]]
    L = 2 * math.pi
    dx = L / o.cells
    M = L**3
    failures = []
    worst = 0.0
    for r in rows:
        A = math.exp(-r["time"])
        E = A * A / 8 if o.field == "tgv3d" else A * A / 4
        Z = 3 * A * A / 8 if o.field == "tgv3d" else A * A / 2
        U = A
        expected = {"mass": (M, M), "kineticEnergy": (E, E), "enstrophy": (Z, Z),
                    "dissipation": (2 * o.nu * Z, 2 * o.nu * Z), "helicity": (0, U * U / dx),
                    "maxDivergence": (0, U / dx)}
        for c in ("momentum_x", "momentum_y", "momentum_z"):
            expected[c] = (0, M * U)
        for c in ("angularMomentum_x", "angularMomentum_y", "angularMomentum_z"):
            expected[c] = (0, M * U * L)
        for name, (value, scale) in expected.items():
            error = abs(r[name] - value) / scale
            worst = max(worst, error)
            if not error <= 1e-12:
                failures.append(f"time {r['time']}: {name} = {r[name]!r}, expected {value!r} "
                                f"(relative error {error:.3g})")
    if len(rows) < 2:
        failures.append(f"{len(rows)} rows, expected at least 2")
    for f in failures:
        print("FAIL:", f)
    print(f"check_closed_forms: {len(rows)} rows, largest relative error {worst:.3g}, "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
