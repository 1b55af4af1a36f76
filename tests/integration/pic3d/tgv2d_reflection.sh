#!/usr/bin/env bash
# pic3d's advection-reflection step (METHODS 2a, splitting = reflection) on the 2D Taylor-Green
# vortex, quadratic kernel, 8 particles per cell, rk2. Usage: tgv2d_reflection.sh viscous | order
#   viscous  nu = 0.01 to t = 25 at maxCo 0.5 (issue 3's case, where firstOrder keeps 0.66-0.68
#            of the exact ratio): E/E0 within 1 % of exp(-4 nu t) at every row for APIC and
#            FLIP at 64^2 and for FLIP at 128^2 (on the staggered grid; the cell-centred grid
#            of the first wave left FLIP at 64^2 at 1.2 %, docs/validation/pic3d.md).
#   order    the vortex translating with (1, 0) (setFields velocity = 1 0 0), 64^2, APIC,
#            nu = 0.01, deltaT = 0.04, 0.02, 0.01 (Courant number about 1, 0.5, 0.25) to t = 2.
#            The vortex's phase (its displacement, from the (1, 1) Fourier mode of U) against
#            the exact t: firstOrder's error is first order in the step (observed order in
#            [0.8, 1.2]); reflection's is smaller at 4 times the step than firstOrder's at the
#            smallest step, at every step (a first-order error with firstOrder's constant would
#            be 4 times larger). Its own order is printed: it sits at the transfers' floor, so it
#            is not asserted (docs/validation/pic3d.md).
source "$(dirname "$0")/common.sh"
mode=$1
two_pi=6.283185307179586
run_case() { # name cells transfer splitting nu end (maxCo CO | deltaT DT) velocity
  local dir="$FIELDKIT_SCRATCH/$1" n=$2 transfer=$3 splitting=$4 nu=$5 end=$6 stepkey=$7 step=$8
  local velocity=$9
  new_case "$dir" "$n $n 1" "$two_pi $two_pi $(awk "BEGIN { print $two_pi / $n }")"
  sed -i "s/^endTime = .*/endTime = $end/; s/^writeInterval = .*/writeInterval = $end/" \
    "$dir/system/controlDict"
  if [ "$stepkey" = maxCo ]; then
    sed -i "s/^deltaT = .*/deltaT = 1/" "$dir/system/controlDict"
    echo "maxCo = $step" >> "$dir/system/controlDict"
  else
    sed -i "s/^deltaT = .*/deltaT = $step/" "$dir/system/controlDict"
  fi
  printf 'nu = %s\n' "$nu" > "$dir/constant/physicalProperties"
  printf 'transfer = %s\nkernel = quadratic\nparticlesPerCell = 8\nadvection = rk2\nsplitting = %s\n' \
    "$transfer" "$splitting" > "$dir/system/pic3dDict"
  printf '[initial]\ntype = taylorGreen2D\nvelocity = %s\n' "$velocity" > "$dir/system/setFieldsDict"
  setFields -case "$dir" > "$dir/log.setFields"
  pic3d -case "$dir" > "$dir/log.pic3d"
}
if [ "$mode" = viscous ]; then
  run_case tgv_apic_64 64 apic reflection 0.01 25 maxCo 0.5 "0 0 0"
  run_case tgv_flip_64 64 flip reflection 0.01 25 maxCo 0.5 "0 0 0"
  run_case tgv_flip_128 128 flip reflection 0.01 25 maxCo 0.5 "0 0 0"
else
  for splitting in reflection firstOrder; do
    for dt in 0.04 0.02 0.01; do
      run_case "moving_${splitting}_$dt" 64 apic "$splitting" 0.01 2 deltaT "$dt" "1 0 0"
    done
  done
fi
$PY - "$FIELDKIT_SCRATCH" "$mode" <<'PYEOF'
import sys, os, numpy as np, h5py
sys.path.insert(0, os.environ["FIELDKIT_SOURCE"] + "/tests/integration/pic3d")
from fkcsv import load_csv
scratch, mode = sys.argv[1], sys.argv[2]
ok = True
if mode == "viscous":
    for run, asserted in (("apic_64", True), ("flip_64", True), ("flip_128", True)):
        d = load_csv(f"{scratch}/tgv_{run}/postProcessing/diagnostics.csv")
        t, E = d["time"], d["kineticEnergy"]
        ratio = (E / E[0]) / np.exp(-4 * 0.01 * t)
        worst = np.max(np.abs(ratio - 1))
        print(f"{run}: reflection, maxCo 0.5: {len(t) - 1} steps, E/E0 / exp(-4 nu t) at t = {t[-1]:g}: "
              f"{ratio[-1]:.4f}, max deviation {worst:.4f}" + ("" if asserted else " (not asserted)"))
        if asserted and not worst <= 0.01:
            print(f"FAIL: {run} with reflection is not within 1 % of the exact decay"); ok = False
else:
    steps = ("0.04", "0.02", "0.01")
    def phase_error(case):
        with h5py.File(f"{case}/2/fields.h5") as f:
            U = f["U"][()]
        ux = U[0, :, :, 0] - np.mean(U[0, :, :, 0])
        n = ux.shape[0]
        x = (np.arange(n) + 0.5) * 2 * np.pi / n
        X, Y = np.meshgrid(x, x)
        # exact: u_x - 1 = a sin(x - t) cos(y): the phase of the (1, 1) mode is the displacement t
        s, c = np.sum(ux * np.sin(X) * np.cos(Y)), np.sum(ux * np.cos(X) * np.cos(Y))
        return np.arctan2(-c, s) - 2.0
    err, energy = {}, {}
    for splitting in ("firstOrder", "reflection"):
        err[splitting] = [phase_error(f"{scratch}/moving_{splitting}_{dt}") for dt in steps]
        energy[splitting] = [load_csv(f"{scratch}/moving_{splitting}_{dt}/postProcessing/diagnostics.csv")["kineticEnergy"][-1] for dt in steps]
        e = np.abs(err[splitting])
        exact_E = 0.5 + 0.25 * np.exp(-4 * 0.01 * 2)
        print(f"{splitting}: phase error at t = 2 for deltaT {', '.join(steps)}: "
              + ", ".join(f"{v:+.2e}" for v in err[splitting])
              + f"; orders {np.log2(e[0] / e[1]):.2f}, {np.log2(e[1] / e[2]):.2f}; E(2) - exact: "
              + ", ".join(f"{v - exact_E:+.2e}" for v in energy[splitting]))
    e1 = np.abs(err["firstOrder"])
    for k in range(2):
        order = np.log2(e1[k] / e1[k + 1])
        if not 0.8 <= order <= 1.2:
            print(f"FAIL: firstOrder's phase error is not first order ({order:.2f})"); ok = False
    worst = np.max(np.abs(err["reflection"]))
    if not worst < e1[-1]:
        print(f"FAIL: reflection's phase error ({worst:.2e}) is not below firstOrder's at a quarter of the step ({e1[-1]:.2e})"); ok = False
sys.exit(0 if ok else 1)
PYEOF
