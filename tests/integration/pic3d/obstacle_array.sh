#!/usr/bin/env bash
# pic3d with an obstacle: Stokes flow through a square array of cylinders. One period of the
# array, the box [0, 1]^2 periodic on every axis (2D: one cell in z), a solid cylinder of
# radius 0.15 at its centre from setFields (solid = true), driven by the body force g = 0.01
# along x, nu = 0.1, rho = 1, APIC, 4 particles per cell, from rest to t = T. The mean velocity
# over the whole period U = (x momentum) / (rho L^2) gives the dimensionless drag
# K = F / (mu U) with F = rho g L^2 (the force on the fluid balances the drag); Re = U 2r / nu
# = 0.016, so Stokes flow. The relaxation time (1 - c) / (nu K) is 0.48, so K settles to 0.1 %
# by t = 4 and to 0.02 % by t = 6.
#   mode lbm3d (T = 4, 32^2): lbm3d runs the same case directory (TRT, half-way bounce-back on
#     the same solid mask, whose faces are pic3d's no-slip faces: the same staircase), and the
#     two K at t = 4 agree within 1.5 % (measured 0.72 %: 20.289 against 20.144; at 64^2 they
#     agree to 0.07 %, so the difference is the two discretisations', converging faster than
#     second order on the shared staircase);
#   mode sanganiAcrivos (long; T = 6, 64^2): K within 1.5 % of Sangani & Acrivos (1982) for a
#     square array, K = 4 pi / (-ln(c)/2 - 0.738 + c - 0.887 c^2 + 2.038 c^3) at the circle's
#     solid fraction c = pi r^2 = 0.0707: K = 19.223 (the series' next term is O(c^4) = 2.5e-5).
#     The staircase's solid fraction, 284 cells of 4096 = 0.0693, is 2 % below the circle's,
#     which moves the formula's K by 1.3 %: the bound. Measured 19.228 (+0.03 %; lbm3d 19.241).
# Both modes: the particle count and mass stay what setFields seeded (none in the solid cells),
# no particle ever sits in a solid cell, and the log names the obstacle and the multigrid solve.
# forceCoefficients on pic3d (referenceVelocity 1; the area 2 r dz and the centre from the
# region): its force F = Cd q A (pressure/ObstacleForce.hpp: the surface balance of the grid's
# equations on the staircase plus the momentum the particles deposit onto the obstacle's faces,
# which the projection sets to 0), averaged over the last unit of time, balances the body force
# on the particles less their momentum's growth, M g - dP/dt (no walls: the obstacle takes the
# rest), to within what PIC's internal forces fail to conserve: the grid's pressure and viscous
# forces reach the particles through the faces' particle masses, which beside the obstacle are
# not the rho V the balance telescopes with. Measured -1.2 % at 32^2 and 64^2 once steady
# (t in [5, 6]; -1.2 % over [3, 4] at 32^2); asserted within 2 %. (Without the faces' deposits
# the surface balance alone was 3.9 % and 2.8 % short.) lbm3d's momentum exchange is printed
# beside it.
source "$(dirname "$0")/common.sh"
mode=${1:?mode: lbm3d or sanganiAcrivos}
n=32 T=4
[ "$mode" = sanganiAcrivos ] && n=64 T=6
dir="$FIELDKIT_SCRATCH/array"
dz=$($PY -c "print(1 / $n)")
new_case "$dir" "$n $n 1" "1 1 $dz"
sed -i "s/^endTime = .*/endTime = $T/; s/^writeInterval = .*/writeInterval = $T/; s/^deltaT = .*/deltaT = 1/" \
  "$dir/system/controlDict"
echo "maxCo = 0.5" >> "$dir/system/controlDict"
printf '\n[functions.cylinder]\ntype = forceCoefficients\nreferenceVelocity = 1\n' >> "$dir/system/controlDict"
printf 'nu = 0.1\ng = 0.01 0 0\n' > "$dir/constant/physicalProperties"
printf 'transfer = apic\nparticlesPerCell = 4\n' > "$dir/system/pic3dDict"
cat > "$dir/system/setFieldsDict" <<SF
[initial]
type = uniform
[region.cylinder]
shape = cylinder
centre = 0.5 0.5 $($PY -c "print(0.5 / $n)")
radius = 0.15
axis = 0 0 1
solid = true
SF
# lbm3d on the same case: tau = 0.8 (lattice viscosity 0.1) at deltaT = dx^2.
lbm="$FIELDKIT_SCRATCH/array_lbm3d"
rm -rf "$lbm" && cp -r "$dir" "$lbm"
sed -i "s/^application = .*/application = lbm3d/; /^maxCo/d; s/^deltaT = .*/deltaT = $($PY -c "print(1 / $n**2)")/" \
  "$lbm/system/controlDict"
printf 'lattice = D3Q19\ncollision = trt\ndiagnosticsInterval = 20\n' > "$lbm/system/lbm3dDict"

setFields -case "$dir" > "$dir/log.setFields"
pic3d -case "$dir" > "$dir/log.pic3d"
grep -q "Obstacles: .* solid cells" "$dir/log.pic3d" || { echo "FAIL: the log names no obstacle"; exit 1; }
grep -q "Pressure: multigrid" "$dir/log.pic3d" || { echo "FAIL: not the multigrid solve"; exit 1; }
setFields -case "$lbm" > "$lbm/log.setFields"
lbm3d -case "$lbm" > "$lbm/log.lbm3d"

$PY - "$dir" "$lbm" "$mode" "$n" "$T" <<'PYEOF'
import math, sys
import h5py, numpy as np
pic, lbm, mode, n, T = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
volume = 1.0 / n  # L^2 times the one cell's depth
g, nu = 0.01, 0.1

def table(case):
    lines = [l for l in open(f"{case}/postProcessing/diagnostics.csv") if not l.startswith("#")]
    head = lines[0].strip().split(",")
    rows = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    return {name: rows[:, c] for c, name in enumerate(head)}

def drag(case):
    d = table(case)
    U = d["momentum_x"][-1] / volume  # rho = 1
    return g / (nu * U), d  # F = rho g L^2 with L = 1

ok = True
Kpic, d = drag(pic)
with h5py.File(f"{pic}/0/fields.h5") as f0, h5py.File(f"{pic}/0/particles.h5") as p0, \
        h5py.File(f"{pic}/{T}/particles.h5") as p1:
    solid = f0["solid"][...]
    seeded, x = p0["x"].shape[0], p1["x"][...]
cell = np.floor(x * n).astype(int)
inSolid = int(solid[0, cell[:, 1] % n, cell[:, 0] % n].sum())
fluidCells = int((solid == 0).sum())
print(f"{n}^2: {int(solid.sum())} solid cells; particles {seeded} seeded, {x.shape[0]} at t = {T}, "
      f"{inSolid} in solid cells")
ok &= seeded == 4 * fluidCells and x.shape[0] == seeded and inSolid == 0
mass = d["mass"]
massDrift = float(np.max(np.abs(mass - mass[0])) / mass[0])
print(f"mass drift {massDrift:.2e} (round-off)")
ok &= massDrift <= 1e-13
def force(case):
    lines = [l for l in open(f"{case}/postProcessing/cylinder/coefficients.csv") if not l.startswith("#")]
    coeff = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    late = coeff[:, 0] >= float(T) - 1
    return float(np.mean(coeff[late, 1])) * 0.5 * (0.3 / n)  # q = 1/2, A = 2 r dz
F = force(pic)
t, P = d["time"], d["momentum_x"]
late = t >= float(T) - 1
growth = (P[-1] - P[late][0]) / (t[-1] - t[late][0])
balance = d["mass"][-1] * g - growth
print(f"forceCoefficients: pic3d F = {F:.6g} over t >= {float(T) - 1}; M g - dP/dt = {balance:.6g} "
      f"({100 * (F / balance - 1):+.2f} %); lbm3d's momentum exchange {force(lbm):.6g}, its body "
      f"force on the fluid {g * volume / n**2 * int((solid == 0).sum()):.6g}")
ok &= abs(F / balance - 1) <= 0.02
Klbm, _ = drag(lbm)
print(f"K = F / (mu U) at t = {T}: pic3d {Kpic:.4f}, lbm3d {Klbm:.4f} ({100 * (Kpic / Klbm - 1):+.2f} %)")
if mode == "lbm3d":
    ok &= abs(Kpic / Klbm - 1) <= 0.015
else:
    c = math.pi * 0.15**2
    Ksa = 4 * math.pi / (-0.5 * math.log(c) - 0.738 + c - 0.887 * c**2 + 2.038 * c**3)
    print(f"Sangani & Acrivos at c = {c:.4f}: K = {Ksa:.4f}; pic3d {100 * (Kpic / Ksa - 1):+.2f} %")
    ok &= abs(Kpic / Ksa - 1) <= 0.015
sys.exit(0 if ok else 1)
PYEOF
# Bad input on the finished case, one line naming the key, exit 1, nothing written: a direct
# solver with an obstacle, a fixed deltaT above the explicit viscous limit dx^2 / (4 nu).
refuse() { # key, then the pic3d arguments
  local key=$1 out rc
  shift
  cp "$dir/postProcessing/diagnostics.csv" "$FIELDKIT_SCRATCH/before.csv"
  set +e
  out=$(pic3d -case "$dir" "$@" 2>&1 >/dev/null)
  rc=$?
  set -e
  echo "$out"
  [ $rc -eq 1 ] && [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && printf '%s' "$out" | grep -q "$key" ||
    { echo "FAIL: $* accepted or not one line naming $key (rc $rc)"; exit 1; }
  cmp -s "$dir/postProcessing/diagnostics.csv" "$FIELDKIT_SCRATCH/before.csv" ||
    { echo "FAIL: the refused run changed diagnostics.csv"; exit 1; }
}
refuse pressureSolver --pic3dDict.pressureSolver=spectral
refuse pressureSolver --pic3dDict.pressureSolver=cosine
sed -i '/^maxCo/d; s/^deltaT = .*/deltaT = 0.01/' "$dir/system/controlDict"
refuse deltaT
echo "obstacle_array $mode: ok"
