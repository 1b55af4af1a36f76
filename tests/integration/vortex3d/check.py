#!/usr/bin/python3
"""Checks of the vortex3d integration tests on postProcessing/diagnostics.csv.

  check.py decay CASE RATE TOL       E(t)/E(0) within TOL (relative) of exp(-RATE t) at every row
  check.py loss CASE MAXLOSS         relative energy loss at the last row <= MAXLOSS; prints it
  check.py order COARSE FINE MIN     log2(loss(COARSE)/loss(FINE)) >= MIN
  check.py ringSpeed CASE GAMMA R DELTA0 NU L TSTART TOL
                                     mean speed of centroid_z from TSTART to the last row within
                                     TOL (relative) of the mean over that window of Saffman's
                                     Gaussian-core speed less the periodic back-flow (METHODS §7)
  check.py taylorGreen3D CASE REFERENCE NU TLAMINAR TOL
                                     prints peak dissipation (both columns: value, time) and E(t)
                                     against the reference (time, E, -dE/dt, enstrophy) as a row of
                                     the error table; asserts |E/E_ref - 1| <= TOL for t <= TLAMINAR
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


def saffmanSpeed(t, gamma, radius, delta0, nu, length):
    """Saffman's speed with delta^2 = delta0^2 + 4 nu t, less the back-flow (2/3) Γ π R² / L³."""
    delta = np.sqrt(delta0**2 + 4 * nu * t)
    free = gamma / (4 * math.pi * radius) * (np.log(8 * radius / delta) - 0.558)
    return free - 2 / 3 * gamma * math.pi * radius**2 / length**3


def ringSpeed(case, gamma, radius, delta0, nu, length, tStart, tol):
    d = table(case)
    t, z = d["time"], d["centroid_z"]
    tEnd = t[-1]
    measured = (z[-1] - np.interp(tStart, t, z)) / (tEnd - tStart)
    ts = np.linspace(tStart, tEnd, 2001)
    predicted = np.trapz(saffmanSpeed(ts, gamma, radius, delta0, nu, length), ts) / (tEnd - tStart)
    err = measured / predicted - 1
    free = np.trapz(saffmanSpeed(ts, gamma, radius, delta0, nu, math.inf), ts) / (tEnd - tStart)
    print(f"{case}: ring speed over t in [{tStart:g}, {tEnd:g}]: measured {measured:.5f}, "
          f"Saffman {free:.5f} less back-flow = {predicted:.5f}, relative error {err:+.3e} "
          f"(tolerance {tol:g})")
    for a, b in zip(np.arange(0, tEnd, 1.0), np.arange(1.0, tEnd + 1e-9, 1.0)):
        u = (np.interp(b, t, z) - np.interp(a, t, z)) / (b - a)
        tw = np.linspace(a, b, 201)
        p = np.trapz(saffmanSpeed(tw, gamma, radius, delta0, nu, length), tw) / (b - a)
        print(f"  t in [{a:g}, {b:g}]: measured {u:.5f}, predicted {p:.5f}, {u / p - 1:+.3e}")
    return 0 if abs(err) <= tol else 1


def peak(t, y):
    """The maximum of the samples y(t), refined by the parabola through it and its neighbours."""
    ok = np.isfinite(y)
    t, y = t[ok], y[ok]
    i = int(np.argmax(y))
    if 0 < i < len(y) - 1:
        coef = np.polyfit(t[i - 1:i + 2] - t[i], y[i - 1:i + 2], 2)
        if coef[0] < 0:
            s = -coef[1] / (2 * coef[0])
            return t[i] + s, np.polyval(coef, s)
    return t[i], y[i]


def taylorGreen3D(case, reference, nu, tLaminar, tol):
    d = table(case)
    ref = np.loadtxt(reference, comments="#")
    tr, er, rater, enstr = ref[:, 0], ref[:, 1], ref[:, 2], ref[:, 3]
    rows = [("dissipation", peak(d["time"], d["dissipation"]), peak(tr, 2 * nu * enstr)),
            ("dissipationFromEnergy", peak(d["time"], d["dissipationFromEnergy"]),
             peak(tr, rater))]
    errors = []
    print(f"{case}: peaks against {reference}")
    for name, (t, v), (t0, v0) in rows:
        ev, et = v / v0 - 1, t / t0 - 1
        errors += [ev, et]
        print(f"  {name}: peak {v:.6f} at t = {t:.3f} (reference {v0:.6f} at {t0:.3f}): "
              f"value {ev:+.2%}, time {et:+.2%}")
    inside = d["time"] <= tr[-1]
    eerr = d["kineticEnergy"][inside] / np.interp(d["time"][inside], tr, er) - 1
    worst = int(np.argmax(np.abs(eerr)))
    errors.append(eerr[worst])
    print(f"  kineticEnergy: max |E/E_ref - 1| = {abs(eerr[worst]):.2%} at "
          f"t = {d['time'][inside][worst]:.2f}")
    for tq in (5, 8, 10, 15, 20):
        if tq <= d["time"][-1]:
            e = np.interp(tq, d["time"], d["kineticEnergy"])
            print(f"    E({tq}) = {e:.6f} (reference {np.interp(tq, tr, er):.6f}, "
                  f"{e / np.interp(tq, tr, er) - 1:+.2%})")
    (ta, va), _ = rows[0][1], rows[0][2]
    (tb, vb) = rows[1][1]
    print(f"  | {case.rstrip('/').split('/')[-1]} | {va:.5f} ({errors[0]:+.1%}) | {ta:.2f} "
          f"({errors[1]:+.1%}) | {vb:.5f} ({errors[2]:+.1%}) | {tb:.2f} ({errors[3]:+.1%}) | "
          f"{abs(errors[4]):.1%} |")
    early = inside & (d["time"] <= tLaminar)
    laminar = np.max(np.abs(d["kineticEnergy"][early] / np.interp(d["time"][early], tr, er) - 1))
    print(f"  laminar phase t <= {tLaminar:g}: max |E/E_ref - 1| = {laminar:.3e} "
          f"(tolerance {tol:g})")
    return 0 if laminar <= tol else 1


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
    if what == "ringSpeed":
        return ringSpeed(sys.argv[2], *[float(v) for v in sys.argv[3:10]])
    if what == "taylorGreen3D":
        return taylorGreen3D(sys.argv[2], sys.argv[3], *[float(v) for v in sys.argv[4:7]])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main())
