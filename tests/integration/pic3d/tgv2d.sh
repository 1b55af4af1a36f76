#!/usr/bin/env bash
# Decaying 2D Taylor-Green vortex (METHODS 7) with pic3d: quadratic kernel, 8 particles per
# cell, 64^2, rk2. Usage: tgv2d.sh viscous | inviscid
#   viscous  (nu = 0.01 to t = 1/(4 nu) = 25): the energy error ln(E/E0 / exp(-4 nu t)) of FLIP
#            and APIC converges at first order in the step (maxCo 0.5 -> 0.25: observed order in
#            [0.8, 1.3]); the added viscosity of every transfer is printed for docs/VALIDATION.md.
#   inviscid (to t = 10, maxCo 0.5): E_PIC < E_APIC <= 1.001 E_FLIP and E_APIC(10)/E(0) >= 0.79
#            (measured 0.798); FLIP's noise about the grid interpolant is printed.
source "$(dirname "$0")/common.sh"
mode=$1
two_pi=6.283185307179586
if [ "$mode" = viscous ]; then
  nu=0.01 end=25 runs="pic:0.5 blend:0.5 flip:0.5 flip:0.25 apic:0.5 apic:0.25"
else
  nu=0 end=10 runs="pic:0.5 flip:0.5 blend:0.5 apic:0.5"
fi
for run in $runs; do
  transfer=${run%%:*} co=${run##*:}
  dir="$FIELDKIT_SCRATCH/tgv_${transfer}_$co"
  new_case "$dir" "64 64 1" "$two_pi $two_pi $(awk "BEGIN { print $two_pi / 64 }")"
  sed -i "s/^endTime = .*/endTime = $end/; s/^writeInterval = .*/writeInterval = $end/; s/^deltaT = .*/deltaT = 1/" \
    "$dir/system/controlDict"
  echo "maxCo = $co" >> "$dir/system/controlDict"
  printf 'nu = %s\n' "$nu" > "$dir/constant/physicalProperties"
  printf 'transfer = %s\nkernel = quadratic\nparticlesPerCell = 8\nadvection = rk2\n' "$transfer" \
    > "$dir/system/pic3dDict"
  printf '[initial]\ntype = taylorGreen2D\n' > "$dir/system/setFieldsDict"
  setFields -case "$dir" > "$dir/log.setFields"
  pic3d -case "$dir" > "$dir/log.pic3d"
done
$PY - "$FIELDKIT_SCRATCH" "$mode" "$nu" "$end" <<'PYEOF'
import sys, os, numpy as np, h5py
sys.path.insert(0, os.environ["FIELDKIT_SOURCE"] + "/tests/integration/pic3d")
from fkcsv import load_csv
scratch, mode, nu, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
def energy(transfer, co):
    d = load_csv(f"{scratch}/tgv_{transfer}_{co}/postProcessing/diagnostics.csv")
    return d["time"], d["kineticEnergy"]
ok = True
if mode == "viscous":
    err = {}
    for transfer, co in (("pic", "0.5"), ("blend", "0.5"), ("flip", "0.5"), ("flip", "0.25"), ("apic", "0.5"), ("apic", "0.25")):
        t, E = energy(transfer, co)
        ratio = (E / E[0]) / np.exp(-4 * nu * t)
        err[transfer, co] = np.log(ratio[-1])
        nu_eff = -np.log(E[-1] / E[0]) / (4 * t[-1])
        print(f"{transfer:5s} maxCo {co:4s}: steps {len(t) - 1:4d}, E/E0 / exp(-4 nu t) at t = {t[-1]:g}: {ratio[-1]:.4f}, "
              f"max deviation {np.max(np.abs(ratio - 1)):.4f}, nu_eff = {nu_eff:.5f} (added {nu_eff - nu:.5f})")
    for transfer in ("flip", "apic"):
        order = np.log2(err[transfer, "0.5"] / err[transfer, "0.25"])
        print(f"{transfer}: energy error order in the step size = {order:.3f}")
        if not 0.8 <= order <= 1.3:
            print(f"FAIL: {transfer} energy error is not first order in the step ({order:.3f})"); ok = False
else:
    E = {tr: energy(tr, "0.5")[1] for tr in ("pic", "flip", "blend", "apic")}
    R = {tr: E[tr][-1] / E[tr][0] for tr in E}
    print("E(10)/E(0): " + ", ".join(f"{tr} = {R[tr]:.6f}" for tr in R))
    if not R["pic"] < R["apic"]: print("FAIL: E_PIC < E_APIC does not hold"); ok = False
    if not R["apic"] <= 1.001 * R["flip"]: print("FAIL: E_APIC <= 1.001 E_FLIP does not hold"); ok = False
    if not R["apic"] >= 0.79: print("FAIL: E_APIC(10)/E(0) >= 0.79 does not hold"); ok = False
    # FLIP's noise: particle velocities about the quadratic B-spline interpolant of the grid U.
    case = f"{scratch}/tgv_flip_0.5"
    with h5py.File(f"{case}/{end}/fields.h5") as f, h5py.File(f"{case}/{end}/particles.h5") as p:
        U = f["U"][0]; x = p["x"][()]; v = p["v"][()]; h = f.attrs["spacing"]
    n = U.shape[0]
    def weights(s):  # quadratic B-spline, cell-centred nodes: base floor(s) - 1
        b = np.floor(s).astype(int) - 1; t = s - (b + 0.5)
        return b, np.stack([0.5 * (1.5 - t) ** 2, 0.75 - (t - 1) ** 2, 0.5 * (t - 0.5) ** 2], axis=1)
    bx, wx = weights(x[:, 0] / h[0]); by, wy = weights(x[:, 1] / h[1])
    interp = np.zeros((len(x), 2))
    for a in range(3):
        for b in range(3):
            interp += (wx[:, a] * wy[:, b])[:, None] * U[(by + b) % n, (bx + a) % n, :2]
    noise = np.mean(np.sum((v[:, :2] - interp) ** 2, axis=1))
    print(f"FLIP noise at t = {end}: <|v_p - I(U)(x_p)|^2> = {noise:.3e} (mean |v_p|^2 = {np.mean(np.sum(v[:, :2]**2, axis=1)):.3e})")
sys.exit(0 if ok else 1)
PYEOF
