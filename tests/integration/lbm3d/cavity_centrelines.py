"""Centre-line velocities of a lid-driven cube (lbm3d output) against Albensoeder & Kuhlmann.

Usage: cavity_centrelines.py CASE_DIR TIME REFERENCE.dat [PLOT.png]
The case: the unit cube, lid y = 1 moving along +x with speed U_lid (meshDict's
boundary.ymax velocity). The paper's cube is [-1/2, 1/2]^3 with the lid x = -1/2 moving in +y,
so paper x = 1/2 - y, paper y = x - 1/2, paper z = z - 1/2; paper v (lid direction) = u_x and
paper u (normal to the lid, positive away from it) = -u_y. Prints the profiles' extrema, their
errors, and the largest deviation at the reference points (all relative to U_lid)."""
import sys
import numpy as np
import h5py

case, time, reference = sys.argv[1], sys.argv[2], sys.argv[3]
plot = sys.argv[4] if len(sys.argv) > 4 else None

with h5py.File(f"{case}/{time}/fields.h5") as f:
    U = f["U"][()]  # (nz, ny, nx, 3)
nz, ny, nx, _ = U.shape
# The lid speed from the meshDict [boundary.ymax] section.
section, lid = None, None
for raw in open(f"{case}/system/meshDict"):
    s = raw.split("#")[0].strip()
    if s.startswith("["):
        section = s
    elif section == "[boundary.ymax]" and s.startswith("velocity"):
        lid = float(s.split("=")[1].split()[0])
if not lid:
    sys.exit("cavity_centrelines.py: no [boundary.ymax] velocity in meshDict")


def mid(n):  # the two cells either side of the mid-plane (n even) or the middle cell
    return (n // 2 - 1, n // 2) if n % 2 == 0 else (n // 2, n // 2)


# Table A: v = u_x along paper x (our y), at x = z = 1/2.
i0, i1 = mid(nx)
k0, k1 = mid(nz)
ux = 0.25 * (U[k0, :, i0, 0] + U[k0, :, i1, 0] + U[k1, :, i0, 0] + U[k1, :, i1, 0]) / lid
y = (np.arange(ny) + 0.5) / ny
# Table B: u = -u_y along paper y (our x), at y = z = 1/2.
j0, j1 = mid(ny)
uy = -0.25 * (U[k0, j0, :, 1] + U[k0, j1, :, 1] + U[k1, j0, :, 1] + U[k1, j1, :, 1]) / lid
x = (np.arange(nx) + 0.5) / nx

ref = {"A": [], "B": []}
for raw in open(reference):
    parts = raw.split()
    if parts and parts[0] in ref:
        ref[parts[0]].append((float(parts[1]), float(parts[2])))
A = np.array(ref["A"])
B = np.array(ref["B"])

# Ours as functions of the paper coordinate (increasing for np.interp).
pa = 0.5 - y
order = np.argsort(pa)
pa, va = pa[order], ux[order]
pb, ub = x - 0.5, uy


def extremum(s, v, kind):
    """The extremum of the sampled profile refined by a parabola through three samples."""
    i = int(np.argmin(v) if kind == "min" else np.argmax(v))
    i = min(max(i, 1), len(v) - 2)
    a, b, c = v[i - 1], v[i], v[i + 1]
    d = a - 2 * b + c
    t = 0.5 * (a - c) / d if d != 0 else 0.0
    h = s[i + 1] - s[i]
    return b - 0.25 * (a - c) * t, s[i] + t * h


rows = []
for name, (s, v), table, kind in (("v_min (table A)", (pa, va), A, "min"),
                                 ("u_min (table B)", (pb, ub), B, "min"),
                                 ("u_max (table B)", (pb, ub), B, "max")):
    value, where = extremum(s, v, kind)
    r = table[np.argmin(table[:, 1])] if kind == "min" else table[np.argmax(table[:, 1])]
    rows.append((name, value, where, r[1], r[0]))
    print(f"{name}: {value:+.5f} at {where:+.4f}   reference {r[1]:+.5f} at {r[0]:+.4f}   "
          f"error {value - r[1]:+.5f} ({100 * (value - r[1]) / abs(r[1]):+.2f} %)")
# At the reference points between the outermost cell centres (the wall values are boundary
# conditions, not samples).
inA = (A[:, 0] >= pa[0]) & (A[:, 0] <= pa[-1])
inB = (B[:, 0] >= pb[0]) & (B[:, 0] <= pb[-1])
devA = np.max(np.abs(np.interp(A[inA, 0], pa, va) - A[inA, 1]))
devB = np.max(np.abs(np.interp(B[inB, 0], pb, ub) - B[inB, 1]))
print(f"largest deviation at the {inA.sum()} + {inB.sum()} interior reference points: "
      f"table A {devA:.5f}, table B {devB:.5f} (U_lid)")

if plot:
    import subprocess
    data = "\n".join(f"{a} {b}" for a, b in zip(pa, va)) + "\ne\n" + \
        "\n".join(f"{a} {b}" for a, b in A) + "\ne\n" + \
        "\n".join(f"{a} {b}" for a, b in zip(pb, ub)) + "\ne\n" + \
        "\n".join(f"{a} {b}" for a, b in B) + "\ne\n"
    script = f"""set terminal pngcairo size 900,600
set output '{plot}'
set xlabel 'centre-line coordinate (axes of Albensoeder and Kuhlmann)'
set ylabel 'velocity / U_lid'
set key top left
set grid
plot '-' w l lw 2 t 'lbm3d v along x', '-' w p pt 7 t 'reference v (table A)', \\
     '-' w l lw 2 t 'lbm3d u along y', '-' w p pt 5 t 'reference u (table B)'
"""
    subprocess.run(["gnuplot"], input=script + data, text=True, check=True)
    print(f"plot: {plot}")
