#!/usr/bin/env bash
# pic3d in a closed box (walls on x and y, z periodic and one cell thick, nu = 0: free slip):
# the Taylor-Green vortex of one period across the box is a steady Euler solution there (u.n = 0
# on every wall), APIC, 32^2, rk2, splitting = reflection (firstOrder's splitting loss, METHODS
# 2a, would take 18 % of the energy here: d ln E/dt = -maxCo dx A k^2 / 2 with k = 2), maxCo 0.5
# to t = 2.
#   - pressureSolver auto is the cosine transforms (the log says so); after every projection the
#     faces' two-point divergence is at round-off (maxDivergence <= 1e-11: |u| ~ 1, dx ~ 0.2,
#     the direct solve's residual ~ 1e-14 amplified by L's condition number ~ 400);
#   - the particle count and mass are exact (walls reflect particles, none is lost) and every
#     particle is inside the box;
#   - the walls act as mirrors (particles/FaceTransfer.hpp): the TGV's periodic neighbours across
#     a wall are exactly its mirror images (u.n odd, u.t even), so the same vortex on the
#     periodic box of the same size, with the same particles seeded, loses the same energy to
#     the transfers: E(2)/E(0) of the two within 0.005 (measured 0.0011; without the images
#     in P2G the walls cost 1.5 % more);
#   - the same case by multigrid (pressureTolerance 1e-10) for 10 steps: solverInfo.csv's
#     residual of every step <= 1e-10 (and the log's line at the write), and the energy of every row within 1e-9 relative of the cosine run's
#     (the two differ by the solve's residual, kappa tau ~ 4e-8 in p, far less in E);
#   - bad input is one line naming the key: pressureSolver = spectral on walls, a tolerance of 0,
#     an outlet face; a solve that cannot reach its tolerance stops the run with a RunError
#     naming the step and the residual.
source "$(dirname "$0")/common.sh"
pi=3.141592653589793
make_box() { # dir solver extra-pic3dDict-lines
  local dir="$FIELDKIT_SCRATCH/$1"
  new_case "$dir" "32 32 1" "$pi $pi $(awk "BEGIN { print $pi / 32 }")"
  sed -i "s/^endTime = .*/endTime = 2/; s/^writeInterval = .*/writeInterval = 2/; s/^deltaT = .*/deltaT = 1/" \
    "$dir/system/controlDict"
  echo "maxCo = 0.5" >> "$dir/system/controlDict"
  printf '[boundary]\nxmin = wall\nxmax = wall\nymin = wall\nymax = wall\n' >> "$dir/system/meshDict"
  printf 'transfer = apic\nkernel = quadratic\nparticlesPerCell = 4\nadvection = rk2\nsplitting = reflection\npressureSolver = %s\n%s' \
    "$2" "${3:-}" > "$dir/system/pic3dDict"
  printf '[initial]\ntype = taylorGreen2D\n' > "$dir/system/setFieldsDict"
  setFields -case "$dir" > "$dir/log.setFields"
}
make_box cosine auto
pic3d -case "$FIELDKIT_SCRATCH/cosine" > "$FIELDKIT_SCRATCH/cosine/log.pic3d"
make_box periodic auto
sed -i '/^\[boundary\]/,$d' "$FIELDKIT_SCRATCH/periodic/system/meshDict"
setFields -case "$FIELDKIT_SCRATCH/periodic" > "$FIELDKIT_SCRATCH/periodic/log.setFields"
pic3d -case "$FIELDKIT_SCRATCH/periodic" > "$FIELDKIT_SCRATCH/periodic/log.pic3d"
grep -q "Pressure: cosine" "$FIELDKIT_SCRATCH/cosine/log.pic3d" || { echo "FAIL: the log does not say cosine"; exit 1; }
make_box multigrid multigrid $'pressureTolerance = 1e-10\n'
sed -i "s/^maxCo = .*/deltaT = 0.02/; s/^deltaT = 1$//; s/^endTime = .*/endTime = 0.2/" \
  "$FIELDKIT_SCRATCH/multigrid/system/controlDict"
make_box cosine10 auto
sed -i "s/^maxCo = .*/deltaT = 0.02/; s/^deltaT = 1$//; s/^endTime = .*/endTime = 0.2/" \
  "$FIELDKIT_SCRATCH/cosine10/system/controlDict"
pic3d -case "$FIELDKIT_SCRATCH/multigrid" > "$FIELDKIT_SCRATCH/multigrid/log.pic3d"
pic3d -case "$FIELDKIT_SCRATCH/cosine10" > "$FIELDKIT_SCRATCH/cosine10/log.pic3d"
$PY - "$FIELDKIT_SCRATCH" <<'PYEOF'
import sys, os, re, numpy as np, h5py
sys.path.insert(0, os.environ["FIELDKIT_SOURCE"] + "/tests/integration/pic3d")
from fkcsv import load_csv
s = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond
d = load_csv(f"{s}/cosine/postProcessing/diagnostics.csv")
E = d["kineticEnergy"]
check(np.max(d["maxDivergence"][1:]) <= 1e-11,
      f"cosine: max maxDivergence after the projections {np.max(d['maxDivergence'][1:]):.2e} <= 1e-11")
check(np.all(d["mass"] == d["mass"][0]), f"cosine: mass {d['mass'][0]!r} exact at every row")
P = load_csv(f"{s}/periodic/postProcessing/diagnostics.csv")["kineticEnergy"]
check(abs(E[-1] / E[0] - P[-1] / P[0]) <= 0.005,
      f"cosine: E(2)/E(0) = {E[-1] / E[0]:.5f} ({len(E) - 1} steps), the periodic box's "
      f"{P[-1] / P[0]:.5f}: within 0.005")
with h5py.File(f"{s}/cosine/2/particles.h5") as f0, h5py.File(f"{s}/cosine/0/particles.h5") as g0:
    x = f0["x"][...]
    check(len(x) == len(g0["x"]), f"cosine: {len(x)} particles at t = 2, as seeded")
    inside = np.all((x[:, 0] >= 0) & (x[:, 0] < np.pi) & (x[:, 1] >= 0) & (x[:, 1] < np.pi))
    check(bool(inside), "cosine: every particle inside the box")
m = load_csv(f"{s}/multigrid/postProcessing/diagnostics.csv")
c = load_csv(f"{s}/cosine10/postProcessing/diagnostics.csv")
rel = np.max(np.abs(m["kineticEnergy"] - c["kineticEnergy"]) / c["kineticEnergy"])
check(len(m["time"]) == len(c["time"]) == 11 and rel <= 1e-9,
      f"multigrid against cosine over 10 steps: energy within {rel:.2e} relative (<= 1e-9)")
info = load_csv(f"{s}/multigrid/postProcessing/solverInfo.csv")
res = info["pressureResidual"]
check(len(res) == 10 and np.max(res) <= 1e-10 and np.allclose(info["time"], m["time"][1:]),
      f"multigrid: solverInfo.csv has the 10 steps' solves ({int(np.max(info['pressureIterations']))} "
      f"iterations at most), largest residual {np.max(res):.2e} <= 1e-10")
check(re.search(r"pressure: \d+ iterations, residual", open(f"{s}/multigrid/log.pic3d").read())
      is not None, "multigrid: the log's line at the write has the last solve")
sys.exit(0 if ok else 1)
PYEOF
# Bad input: one line naming file and key, exit 1, before any step.
bad() { # name expected-text dictionary-overrides...
  local name=$1 text=$2; shift 2
  set +e
  out=$(pic3d -case "$FIELDKIT_SCRATCH/cosine10" "$@" 2>&1 >/dev/null)
  rc=$?
  set -e
  [ $rc -eq 1 ] && [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && printf '%s' "$out" | grep -q "$text" ||
    { echo "FAIL: $name: rc $rc, '$out'"; exit 1; }
  echo "ok: $name: $out"
}
bad "spectral on walls" "pressureSolver" --pic3dDict.pressureSolver=spectral
bad "zero tolerance" "pressureTolerance" --pic3dDict.pressureTolerance=0
bad "an outlet" "boundary.xmax" --meshDict.boundary.xmax=outlet
set +e
out=$(pic3d -case "$FIELDKIT_SCRATCH/cosine10" --pic3dDict.pressureSolver=multigrid \
  --pic3dDict.pressureTolerance=1e-15 --pic3dDict.pressureMaxIterations=2 2>&1 >/dev/null)
rc=$?
set -e
[ $rc -ne 0 ] && printf '%s' "$out" | grep -q "step 1: the multigrid pressure solve stopped at relative residual" ||
  { echo "FAIL: an unreachable tolerance: rc $rc, '$out'"; exit 1; }
echo "ok: an unreachable tolerance: $out"
echo "closed_box: ok"
