#!/usr/bin/env bash
# lbm3d warns once when the sampled lattice Mach number first exceeds 0.1 (issue 19), on a fresh
# start as on a restart: a periodic box at rest under a body force, u = g (t + deltaT/2) (the
# velocity with half the step's force, METHODS 4), lattice velocity u deltaT/dx and Ma = that/c_s
# = 0.08 sqrt(3) u here, so Ma passes 0.1 at u = 0.7217, t = 0.7167; the run to t = 0.9 must say
# so once, at the first sample after it (t = 0.72), and a restart from t = 0.9 (Ma 0.125 from the
# start) once as well.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SCRATCH:?}"
export PATH="$FIELDKIT_BIN:$PATH"
fail() { echo "FAIL: $*" >&2; exit 1; }
d="$FIELDKIT_SCRATCH/accelerating"
rm -rf "$d" && mkdir -p "$d/system" "$d/constant"
printf 'application = lbm3d\nendTime = 1\ndeltaT = 0.01\nwriteInterval = 0.9\nstartFrom = latestTime\n' \
  > "$d/system/controlDict"
printf 'cells = 8 8 1\nlength = 1 1 0.125\n' > "$d/system/meshDict"
printf 'nu = 0.1\ng = 1 0 0\n' > "$d/constant/physicalProperties"
printf 'diagnosticsInterval = 1\n' > "$d/system/lbm3dDict"
printf '[initial]\ntype = uniform\n' > "$d/system/setFieldsDict"
setFields -case "$d" > "$d/log.setFields"
lbm3d -case "$d" --controlDict.endTime=0.9 > "$d/log.1"
lbm3d -case "$d" > "$d/log.2"
for log in log.1 log.2; do
  n=$(grep -c "Warning.*lattice Mach number" "$d/$log" || true)
  [ "$n" -eq 1 ] || fail "$log: $n Mach warnings, expected 1: $(grep Mach "$d/$log")"
  grep "Warning.*lattice Mach number" "$d/$log"
done
t=$(grep "Warning.*of the flow at time" "$d/log.1" | sed 's/.* at time \([0-9.]*\) .*/\1/')
/usr/bin/python3 -c "import sys; t = float('$t'); sys.exit(0 if 0.7167 < t <= 0.72 + 1e-9 else 1)" ||
  fail "the warning came at t = $t, expected the first sample after 0.7167 (0.72)"
echo "mach_warning: ok"
