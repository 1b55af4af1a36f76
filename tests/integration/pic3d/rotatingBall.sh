#!/usr/bin/env bash
# A rigidly rotating ball of particles (radius L/5 at the box centre, projection none, g = 0,
# nu = 0, euler, Omega t_end = 1) through setFields and pic3d: with APIC and the quadratic and
# cubic kernels the total angular momentum (METHODS 6, with the affine part) stays constant to
# 1e-12 relative over all steps; PIC loses a fraction, printed.
source "$(dirname "$0")/common.sh"
for run in apic:quadratic apic:cubic pic:quadratic; do
  transfer=${run%%:*} kernel=${run##*:}
  dir="$FIELDKIT_SCRATCH/ball_${transfer}_$kernel"
  new_case "$dir" "24 24 24" "1 1 1"
  sed -i 's/^deltaT = .*/deltaT = 0.05/; s/^writeInterval = .*/writeInterval = 0.5/' "$dir/system/controlDict"
  printf 'transfer = %s\nkernel = %s\nadvection = euler\nprojection = none\n' "$transfer" "$kernel" \
    > "$dir/system/pic3dDict"
  cat > "$dir/system/setFieldsDict" <<SF
[initial]
type = rigidRotation
angularVelocity = 0 0 1
centre = 0.5 0.5 0.5
seedParticles = false
[region.ball]
shape = sphere
centre = 0.5 0.5 0.5
radius = 0.2
seedParticles = true
SF
  setFields -case "$dir" > "$dir/log.setFields"
  pic3d -case "$dir" > "$dir/log.pic3d"
done
$PY - "$FIELDKIT_SCRATCH" <<'PYEOF'
import sys, os, numpy as np
sys.path.insert(0, os.environ['FIELDKIT_SOURCE'] + '/tests/integration/pic3d')
from fkcsv import load_csv
scratch = sys.argv[1]
ok = True
for run in ("apic_quadratic", "apic_cubic", "pic_quadratic"):
    d = load_csv(f"{scratch}/ball_{run}/postProcessing/diagnostics.csv")
    L = np.stack([d["angularMomentum_x"], d["angularMomentum_y"], d["angularMomentum_z"]], axis=1)
    change = np.max(np.linalg.norm(L - L[0], axis=1)) / np.linalg.norm(L[0])
    print(f"{run}: {len(d['time'])} rows, max |L - L0|/|L0| = {change:.3e}, L_z(end)/L_z(0) = {L[-1, 2] / L[0, 2]:.6f}")
    if run.startswith("apic") and not change <= 1e-12:
        print(f"FAIL: {run} angular momentum changed by {change:.3e} > 1e-12"); ok = False
    if run.startswith("pic") and not L[-1, 2] / L[0, 2] < 0.99:
        print("FAIL: PIC should lose angular momentum"); ok = False
sys.exit(0 if ok else 1)
PYEOF
