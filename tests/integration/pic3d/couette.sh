#!/usr/bin/env bash
# pic3d with viscosity and walls: plane Couette flow. A channel periodic in x, a no-slip wall at
# y = 0 and a lid at y = 1 moving at U = 1 (meshDict movingWall), nu = 0.1, 16^2, APIC, started
# from rest. The steady state u_x = U y is linear, which the staggered 7-point Laplacian with the
# walls' no-slip images holds exactly and which APIC's transfers reproduce exactly (an affine
# field), so after t = 10 (the slowest mode, sin(pi y), decays as exp(-pi^2 nu t) = 5e-5) the
# cell means U_x at the centres are within 2e-4 U of y_c (measured 3.3e-5: the sine mode's
# 2/pi exp(-pi^2 nu t) = 3.3e-5), and U_y, which only the non-affine transient feeds through the
# particles' jitter (an affine u_x(y) deposits with no x dependence), stays below that
# deviation (measured 1.1e-8).
#   - maxCo 0.5 is capped by the explicit viscous limit dx^2 / (4 nu) = 0.0097656 (the log
#     says so; every step's deltaT at most that);
#   - a fixed deltaT above the limit is one line naming controlDict's deltaT, exit 1, before
#     anything is written (diagnostics.csv keeps its rows).
source "$(dirname "$0")/common.sh"
dir="$FIELDKIT_SCRATCH/couette"
new_case "$dir" "16 16 1" "1 1 0.0625"
sed -i "s/^endTime = .*/endTime = 10/; s/^writeInterval = .*/writeInterval = 10/; s/^deltaT = .*/deltaT = 1/" \
  "$dir/system/controlDict"
echo "maxCo = 0.5" >> "$dir/system/controlDict"
printf '[boundary]\nymin = wall\nymax = movingWall\n[boundary.ymax]\nvelocity = 1 0 0\n' >> "$dir/system/meshDict"
printf 'nu = 0.1\n' > "$dir/constant/physicalProperties"
printf 'transfer = apic\nkernel = quadratic\nparticlesPerCell = 4\nadvection = rk2\n' > "$dir/system/pic3dDict"
printf '[initial]\ntype = uniform\n' > "$dir/system/setFieldsDict"
setFields -case "$dir" > "$dir/log.setFields"
pic3d -case "$dir" > "$dir/log.pic3d"
grep -q "Viscosity: explicit with walls (no slip; lids move), deltaT <= 0.00976" "$dir/log.pic3d" ||
  { echo "FAIL: the log does not state the viscous limit"; exit 1; }
$PY - "$dir" <<'PYEOF'
import sys, numpy as np, h5py
d = sys.argv[1]
with h5py.File(f"{d}/10/fields.h5") as f:
    U = f["U"][...]          # (nz, ny, nx, 3)
y = (np.arange(16) + 0.5) / 16
ux = U[0, :, :, 0]
err = np.max(np.abs(ux - y[:, None]))
uy = np.max(np.abs(U[0, :, :, 1]))
print(f"Couette at t = 10: max |U_x - y| = {err:.2e}, max |U_y| = {uy:.2e}")
ok = err <= 2e-4 and uy <= err
sys.exit(0 if ok else 1)
PYEOF
# The finished case with a fixed deltaT above the limit (and no maxCo): refused before anything
# is read or written.
fixed="$FIELDKIT_SCRATCH/fixed"
rm -rf "$fixed" && cp -r "$dir" "$fixed"
sed -i '/^maxCo/d; s/^deltaT = .*/deltaT = 0.01/' "$fixed/system/controlDict"
cp "$fixed/postProcessing/diagnostics.csv" "$FIELDKIT_SCRATCH/before.csv"
set +e
out=$(pic3d -case "$fixed" 2>&1 >/dev/null)
rc=$?
set -e
echo "$out"
[ $rc -eq 1 ] && printf '%s' "$out" | grep -q "deltaT" && [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] ||
  { echo "FAIL: a deltaT above the viscous limit: rc $rc"; exit 1; }
cmp -s "$fixed/postProcessing/diagnostics.csv" "$FIELDKIT_SCRATCH/before.csv" ||
  { echo "FAIL: the refused run changed diagnostics.csv"; exit 1; }
echo "couette: ok"
